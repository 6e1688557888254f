#pragma once
// The split-sum lookup table of the environment's specular term (shading.md I2; Karis 2013):
// for the BRDF of (D1)-(D6) with Schlick's Fresnel F = f0 (1 - Fc) + Fc, Fc = (1 - V.H)^5,
// its directional albedo is f0 A + B with
//   A(NdotV, roughness) = integral of (1 - Fc) Vis D N.L dL,  B = integral of Fc Vis D N.L dL
// over the hemisphere about N. Tabulated at texel centres, NdotV along x, roughness along y.
#include <vector>

#include <glm/glm.hpp>

namespace lucent {

struct BrdfLut {
  int size = 0;
  std::vector<glm::vec2> scaleBias;  // (A, B), row-major: x NdotV, y roughness
};

// A and B at one point, estimated with `samples` GGX-distributed half vectors (ggx_sampling.h).
glm::dvec2 splitSumScaleBias(double NdotV, double roughness, int samples);

// The table of `size` x `size` texel centres. The one the renderer samples is
// builtin_lighting.h's brdfLut(), made by this at build time.
BrdfLut computeBrdfLut(int size, int samples);

}  // namespace lucent
