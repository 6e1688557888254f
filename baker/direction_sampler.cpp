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

// The first two Sobol dimensions: van der Corput, and the XOR of the direction numbers
// v_k = v_{k-1} ^ (v_{k-1} >> 1), v_0 = 2^31, over the set bits k of the index. The second
// is read a byte of the index at a time from tables: the shuffled index has all 32 bits
// in play, and a loop over them costs more than the ray.
struct Sobol1Tables {
  uint32_t byte[4][256];
  Sobol1Tables() {
    uint32_t v[32];
    v[0] = 1u << 31;
    for (int k = 1; k < 32; ++k) v[k] = v[k - 1] ^ (v[k - 1] >> 1);
    for (int b = 0; b < 4; ++b) {
      for (int x = 0; x < 256; ++x) {
        uint32_t r = 0;
        for (int bit = 0; bit < 8; ++bit)
          if (x & (1 << bit)) r ^= v[8 * b + bit];
        byte[b][x] = r;
      }
    }
  }
};
const Sobol1Tables kSobol1;

uint32_t sobol0(uint32_t i) { return reverseBits(i); }
uint32_t sobol1(uint32_t i) {
  return kSobol1.byte[0][i & 255] ^ kSobol1.byte[1][(i >> 8) & 255] ^ kSobol1.byte[2][(i >> 16) & 255] ^ kSobol1.byte[3][i >> 24];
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
    : sampling_(sampling), seed_(hashCombine(pointKey, seed)), dimensionSeed_{hash32(seed_ ^ 0xa511e9b3u), hash32(seed_ ^ 0x63d83595u)} {}

glm::vec2 DirectionSampler::sample(uint32_t i) const {
  if (sampling_ == Sampling::Independent) {
    return {unitFloat(hashCombine(seed_, 2 * i)), unitFloat(hashCombine(seed_, 2 * i + 1))};
  }
  // Each dimension Owen-scrambled on its own (Burley 2020). The first 2^m points stay a
  // (0,m,2)-net; with only two dimensions, there is nothing to decorrelate by shuffling
  // the index as well.
  return {unitFloat(owenScramble(sobol0(i), dimensionSeed_[0])), unitFloat(owenScramble(sobol1(i), dimensionSeed_[1]))};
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
