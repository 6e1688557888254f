#include "direction_sampler.h"

#include <cmath>

namespace lucent::bake {
namespace {

uint32_t reverseBits(uint32_t x) {
  x = (x << 16) | (x >> 16);
  x = ((x & 0x00ff00ffu) << 8) | ((x & 0xff00ff00u) >> 8);
  x = ((x & 0x0f0f0f0fu) << 4) | ((x & 0xf0f0f0f0u) >> 4);
  x = ((x & 0x33333333u) << 2) | ((x & 0xccccccccu) >> 2);
  x = ((x & 0x55555555u) << 1) | ((x & 0xaaaaaaaau) >> 1);
  return x;
}

// Laine and Karras' hash permutation: each bit is flipped by a function of the bits
// below it only, which on the reversed value is a nested uniform (Owen) scramble.
uint32_t laineKarras(uint32_t x, uint32_t seed) {
  x += seed;
  x ^= x * 0x6c50b47cu;
  x ^= x * 0xb82f1e52u;
  x ^= x * 0xc7afe638u;
  x ^= x * 0x8d22f6e6u;
  return x;
}

uint32_t owenScramble(uint32_t x, uint32_t seed) { return reverseBits(laineKarras(reverseBits(x), seed)); }

// The first two Sobol dimensions: van der Corput, and the sequence of direction numbers
// v_k = v_{k-1} ^ (v_{k-1} >> 1).
uint32_t sobol0(uint32_t i) { return reverseBits(i); }
uint32_t sobol1(uint32_t i) {
  uint32_t v = 1u << 31, r = 0;
  for (; i; i >>= 1, v ^= v >> 1)
    if (i & 1) r ^= v;
  return r;
}

float unitFloat(uint32_t x) { return static_cast<float>(x >> 8) * 0x1p-24f; }  // [0,1), exactly representable

}  // namespace

uint32_t hash32(uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

DirectionSampler::DirectionSampler(Sampling sampling, uint32_t pointKey, uint32_t seed)
    : sampling_(sampling), seed_(hashCombine(pointKey, seed)) {}

glm::vec2 DirectionSampler::sample(uint32_t i) const {
  if (sampling_ == Sampling::Independent) {
    return {unitFloat(hashCombine(seed_, 2 * i)), unitFloat(hashCombine(seed_, 2 * i + 1))};
  }
  // Burley 2020: shuffle the index by an Owen scramble, then scramble each dimension.
  const uint32_t index = owenScramble(i, seed_);
  return {unitFloat(owenScramble(sobol0(index), hash32(seed_ ^ 0xa511e9b3u))),
          unitFloat(owenScramble(sobol1(index), hash32(seed_ ^ 0x63d83595u)))};
}

glm::vec3 cosineHemisphere(glm::vec2 u) {
  // Shirley-Chiu concentric mapping of [0,1)^2 onto the unit disk.
  const float a = 2.0f * u.x - 1.0f, b = 2.0f * u.y - 1.0f;
  float r = 0, phi = 0;
  if (a == 0 && b == 0) return {0, 0, 1};
  constexpr float quarterPi = 0.78539816339744831f;
  if (std::abs(a) > std::abs(b)) {
    r = a;
    phi = quarterPi * (b / a);
  } else {
    r = b;
    phi = 2.0f * quarterPi - quarterPi * (a / b);
  }
  const float x = r * std::cos(phi), y = r * std::sin(phi);
  return {x, y, std::sqrt(std::max(0.0f, 1.0f - x * x - y * y))};
}

Frame::Frame(glm::vec3 n) : z(n) {
  const float sign = std::copysign(1.0f, n.z);
  const float a = -1.0f / (sign + n.z);
  const float b = n.x * n.y * a;
  x = {1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x};
  y = {b, sign + n.y * n.y * a, -n.y};
}

}  // namespace lucent::bake
