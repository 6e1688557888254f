#pragma once
// Ray directions for the thickness estimator (baking.md): cosine-weighted about the
// inverted normal. The K directions of one surface point are the first K points of a 2D
// Sobol sequence, Owen-scrambled with seeds hashed from (point key, bake seed): stratified
// for each point (a (0,m,2)-net when K = 2^m), independent between neighbours, and a
// function of the key alone, so the result is the same whatever thread bakes the point.
#include <cstdint>

#include <glm/glm.hpp>

#include "core/bake_settings.h"

namespace lucent::bake {

// A 32-bit hash with good avalanche (the "lowbias32" finaliser).
uint32_t hash32(uint32_t x);
inline uint32_t hashCombine(uint32_t a, uint32_t b) { return hash32(a ^ (hash32(b) + 0x9e3779b9u + (a << 6) + (a >> 2))); }

class DirectionSampler {
 public:
  DirectionSampler(Sampling sampling, uint32_t pointKey, uint32_t seed);
  // The i-th sample in [0,1)^2.
  glm::vec2 sample(uint32_t i) const;

 private:
  Sampling sampling_;
  uint32_t seed_;
  uint32_t dimensionSeed_[2];
};

// Malley's method: the concentric disk mapping lifted to the hemisphere about +z, so
// the density is cos(theta)/pi.
glm::vec3 cosineHemisphere(glm::vec2 u);

// An orthonormal basis with `n` as its third axis (Duff et al. 2017, branch-free).
struct Frame {
  glm::vec3 x, y, z;
  explicit Frame(glm::vec3 n);
  glm::vec3 toWorld(glm::vec3 v) const { return x * v.x + y * v.y + z * v.z; }
};

}  // namespace lucent::bake
