#include "environment/brdf_lut.h"

#include <algorithm>
#include <cmath>

#include "environment/ggx_sampling.h"
#include "environment/sheen_lobe.h"

namespace lucent {
namespace {

// Vis of shading.md (D5), in double.
double smithVisibility(double NdotL, double NdotV, double alpha) {
  const double a2 = alpha * alpha;
  const double denominator = NdotL * std::sqrt(NdotV * NdotV * (1 - a2) + a2) + NdotV * std::sqrt(NdotL * NdotL * (1 - a2) + a2);
  return denominator > 0 ? 0.5 / denominator : 0;
}

}  // namespace

glm::dvec2 splitSumScaleBias(double NdotV, double roughness, int samples) {
  const double alpha = roughness * roughness;
  const glm::dvec3 V(std::sqrt(std::max(0.0, 1 - NdotV * NdotV)), 0, NdotV);
  glm::dvec2 sum(0);
  for (int i = 0; i < samples; ++i) {
    const glm::dvec3 H = sampleGgxHalfVector(hammersley(i, samples), alpha);
    const double VdotH = glm::dot(V, H);
    const glm::dvec3 L = 2 * VdotH * H - V;
    if (L.z <= 0 || VdotH <= 0) continue;
    // D N.L Vis / pdf(L), pdf(L) = D N.H / (4 V.H).
    const double weight = smithVisibility(L.z, NdotV, alpha) * L.z * 4 * VdotH / H.z;
    const double fc = std::pow(1 - VdotH, 5);
    sum += weight * glm::dvec2(1 - fc, fc);
  }
  return sum / double(samples);
}

double sheenAlbedo(double NdotV, double sheenRoughness, int samples) {
  const double alpha = sheenAlpha(sheenRoughness);
  const glm::dvec3 V(std::sqrt(std::max(0.0, 1 - NdotV * NdotV)), 0, NdotV);
  double sum = 0;
  for (int i = 0; i < samples; ++i) {
    const glm::dvec3 H = sampleCharlieHalfVector(hammersley(i, samples), alpha);
    const double VdotH = glm::dot(V, H);
    const glm::dvec3 L = 2 * VdotH * H - V;
    if (L.z <= 0 || VdotH <= 0 || H.z <= 0) continue;
    // D_s Vis_s N.L / pdf(L), pdf(L) = D_s N.H / (4 V.H).
    sum += sheenVisibility(L.z, NdotV, alpha) * L.z * 4 * VdotH / H.z;
  }
  return sum / samples;
}

BrdfLut computeBrdfLut(int size, int samples) {
  BrdfLut lut{size, {}};
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const double NdotV = (x + 0.5) / size, roughness = (y + 0.5) / size;
      const glm::dvec2 ab = splitSumScaleBias(NdotV, roughness, samples);
      lut.texels.emplace_back(ab.x, ab.y, sheenAlbedo(NdotV, roughness, samples), 0);
    }
  return lut;
}

}  // namespace lucent
