#pragma once
// Importance sampling of the GGX distribution (shading.md D4), shared by the specular
// prefilter and the BRDF lookup table: half vectors H drawn with pdf(H) = D(H) (N.H), from a
// Hammersley point set, so that both are deterministic.
#include <cmath>
#include <cstdint>
#include <numbers>

#include <glm/glm.hpp>

namespace lucent {

// The i-th of n points of the Hammersley set in [0, 1)^2.
inline glm::dvec2 hammersley(uint32_t i, uint32_t n) {
  uint32_t bits = i;
  bits = (bits << 16u) | (bits >> 16u);
  bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
  bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
  bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
  bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
  return {(i + 0.5) / n, bits * 2.3283064365386963e-10};
}

// A half vector about +Z for GGX of roughness alpha = roughness^2: cos^2 theta_h = (1 - xi) / (1 + (alpha^2 - 1) xi).
inline glm::dvec3 sampleGgxHalfVector(glm::dvec2 xi, double alpha) {
  const double phi = 2 * std::numbers::pi * xi.x;
  const double cos2 = (1 - xi.y) / (1 + (alpha * alpha - 1) * xi.y);
  const double cosTheta = std::sqrt(cos2), sinTheta = std::sqrt(std::max(0.0, 1 - cos2));
  return {sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta};
}

// D(H) of shading.md (D4), in double.
inline double ggxDistribution(double NdotH, double alpha) {
  const double a2 = alpha * alpha, d = NdotH * NdotH * (a2 - 1) + 1;
  return d > 0 ? a2 / (std::numbers::pi * d * d) : 0;
}

// An orthonormal frame whose third axis is n (Duff et al. 2017).
inline glm::dmat3 frameAround(const glm::dvec3& n) {
  const double sign = std::copysign(1.0, n.z), a = -1 / (sign + n.z), b = n.x * n.y * a;
  return {glm::dvec3(1 + sign * n.x * n.x * a, sign * b, -sign * n.x), glm::dvec3(b, sign + n.y * n.y * a, -n.y), n};
}

}  // namespace lucent
