#include "shading_reference.h"

#include <cmath>

namespace lucent::reference {
namespace {

constexpr double kPi = 3.14159265358979323846;

glm::dvec3 unit(glm::dvec3 v) {
  const double l = glm::length(v);
  return l > 0 ? v / l : glm::dvec3(0);
}

// E and L for light k: docs/shading.md (L1) directional, (L2) point and spot, (L3) the cone.
glm::dvec3 irradiance(const Light& light, glm::dvec3 p, double minDistance, glm::dvec3& L) {
  if (light.type == LightType::Directional) {
    L = -unit(light.direction);
    return light.radiantColor;
  }
  const double d = glm::length(light.position - p);
  L = d > 0 ? (light.position - p) / d : glm::dvec3(0);
  double win = 1;
  if (light.range > 0) win = std::clamp(1 - std::pow(d / light.range, 4), 0.0, 1.0);
  glm::dvec3 E = light.radiantColor * win / std::max(d * d, minDistance * minDistance);
  if (light.type == LightType::Spot) {
    const double cd = glm::dot(unit(light.direction), -L);
    const double s = std::clamp((cd - light.cosOuter) / std::max(light.cosInner - light.cosOuter, 1e-7), 0.0, 1.0);
    E *= s * s;
  }
  return E;
}

// docs/shading.md (D1)-(D6): the glTF BRDF times E and NdotL.
glm::dvec3 brdfDirect(glm::dvec3 N, glm::dvec3 V, glm::dvec3 L, glm::dvec3 E, glm::dvec3 cDiff, glm::dvec3 f0, double alpha) {
  const double NdotL = std::clamp(glm::dot(N, L), 0.0, 1.0);
  if (NdotL <= 0) return glm::dvec3(0);
  const double NdotV = std::clamp(glm::dot(N, V), 0.0, 1.0);
  const glm::dvec3 H = glm::length(L + V) > 0 ? unit(L + V) : N;
  const glm::dvec3 F = f0 + (1.0 - f0) * std::pow(1 - std::abs(glm::dot(V, H)), 5);
  const glm::dvec3 fDiffuse = (1.0 - F) * cDiff / kPi;
  const double a2 = alpha * alpha, NdotH = std::clamp(glm::dot(N, H), 0.0, 1.0);
  const double dd = NdotH * NdotH * (a2 - 1) + 1;
  const double D = kPi * dd * dd > 0 ? a2 / (kPi * dd * dd) : 0;
  const double den = NdotL * std::sqrt(NdotV * NdotV * (1 - a2) + a2) + NdotV * std::sqrt(NdotL * NdotL * (1 - a2) + a2);
  const double Vis = den > 0 ? 0.5 / den : 0;
  return (fDiffuse + F * D * Vis) * E * NdotL;
}

}  // namespace

Radiance shade(const SurfaceInputs& s, const MaterialInputs& m, const ResolvedScene& scene) {
  const Camera& cam = scene.camera;
  const glm::dvec3 N = unit(s.normal);
  const glm::dvec3 V = cam.projection == Projection::Orthographic ? -cam.forward : unit(cam.eye - s.position);
  const glm::dvec3 cDiff = s.baseColor * (1 - s.metallic);
  const glm::dvec3 f0 = glm::mix(glm::dvec3(0.04), s.baseColor, s.metallic);
  const double alpha = s.roughness * s.roughness;
  Radiance r;
  r.emission = s.emission;
  r.ambient = cDiff * scene.ambient * s.occlusion;
  for (const Light& light : scene.lights) {
    glm::dvec3 L;
    const glm::dvec3 E = irradiance(light, s.position, scene.minLightDistance, L);
    r.direct += brdfDirect(N, V, L, E, cDiff, f0, alpha);
    if (!m.translucent) continue;
    const glm::dvec3 vLT = L + N * m.distortion;
    const double x = std::clamp(glm::dot(V, -vLT), 0.0, 1.0);
    const double back = (m.power == 0 ? 1.0 : std::pow(x, m.power)) * m.scale * light.translucencyScale;
    r.translucency += (cDiff / kPi) * E * (back + m.ambient) * s.thickness;
  }
  return r;
}

}  // namespace lucent::reference
