#pragma once
// The sheen lobe of KHR_materials_sheen (shading.md H1, H2), in double, for the sheen's
// directional albedo in the BRDF table (brdf_lut.h): the "Charlie" distribution of Conty and
// Kulla (2017), its visibility, and half vectors drawn with pdf(H) = D(H) (N.H).
#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/glm.hpp>

namespace lucent {

// (H0) alpha_s = max(sheenRoughness, 1e-3)^2: the floor keeps 1/alpha_s finite in single precision.
inline double sheenAlpha(double sheenRoughness) {
  const double r = std::max(sheenRoughness, 1e-3);
  return r * r;
}

// (H1) D_s = (2 + 1/alpha) sin(theta_h)^(1/alpha) / (2 pi), sin^2 theta_h = 1 - (N.H)^2. It
// integrates to 1 against N.H over the hemisphere, as a microfacet distribution must.
inline double charlieDistribution(double NdotH, double alpha) {
  const double sin2 = std::max(0.0, 1 - NdotH * NdotH);
  return (2 + 1 / alpha) * std::pow(sin2, 0.5 / alpha) / (2 * std::numbers::pi);
}

// Lambda of (H2): the fit of Conty and Kulla, as KHR_materials_sheen states it.
inline double sheenLambda(double cosTheta, double alpha) {
  auto l = [&](double x) {
    const double t = (1 - alpha) * (1 - alpha);
    const double a = 21.5473 + (25.3245 - 21.5473) * t, b = 3.82987 + (3.32435 - 3.82987) * t;
    const double c = 0.19823 + (0.16801 - 0.19823) * t, d = -1.97760 + (-1.27393 + 1.97760) * t;
    const double e = -4.32054 + (-4.85967 + 4.32054) * t;
    return a / (1 + b * std::pow(x, c)) + d * x + e;
  };
  return cosTheta < 0.5 ? std::exp(l(cosTheta)) : std::exp(2 * l(0.5) - l(1 - cosTheta));
}

// (H2) Vis_s = 1 / ((1 + Lambda(N.V) + Lambda(N.L)) 4 (N.V) (N.L)), clamped to [0, 1].
inline double sheenVisibility(double NdotL, double NdotV, double alpha) {
  const double denominator = (1 + sheenLambda(NdotV, alpha) + sheenLambda(NdotL, alpha)) * 4 * NdotV * NdotL;
  return denominator > 0 ? std::clamp(1 / denominator, 0.0, 1.0) : 0;
}

// A half vector about +Z drawn from D_s: its cumulative distribution in theta is
// sin(theta)^(2 + 1/alpha), so sin(theta) = xi^(alpha / (2 alpha + 1)).
inline glm::dvec3 sampleCharlieHalfVector(glm::dvec2 xi, double alpha) {
  const double phi = 2 * std::numbers::pi * xi.x;
  const double sinTheta = std::pow(xi.y, alpha / (2 * alpha + 1)), cosTheta = std::sqrt(std::max(0.0, 1 - sinTheta * sinTheta));
  return {sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta};
}

}  // namespace lucent
