#pragma once
// The split-sum lookup table of the environment's specular term (shading.md I2; Karis 2013):
// for the BRDF of (D1)-(D6) with Schlick's Fresnel F = f0 (1 - Fc) + Fc, Fc = (1 - V.H)^5,
// its directional albedo is f0 A + B with
//   A(NdotV, roughness) = integral of (1 - Fc) Vis D N.L dL,  B = integral of Fc Vis D N.L dL
// over the hemisphere about N; and the directional albedo of KHR_materials_sheen's lobe
// (shading.md H4), E_s(NdotV, sheenRoughness) = integral of D_s Vis_s N.L dL (sheen_lobe.h).
// Tabulated at texel centres, NdotV along x, roughness along y.
#include <vector>

#include <glm/glm.hpp>

namespace lucent {

struct BrdfLut {
  int size = 0;
  std::vector<glm::vec4> texels;  // (A, B, E_s, 0), row-major: x NdotV, y roughness
};

// A and B at one point, estimated with `samples` GGX-distributed half vectors (ggx_sampling.h).
glm::dvec2 splitSumScaleBias(double NdotV, double roughness, int samples);

// E_s at one point, estimated with `samples` half vectors drawn from D_s.
double sheenAlbedo(double NdotV, double sheenRoughness, int samples);

// The table of `size` x `size` texel centres. The one the renderer samples is
// builtin_lighting.h's brdfLut(), made by this at build time.
BrdfLut computeBrdfLut(int size, int samples);

}  // namespace lucent
