#include "environment/studio_environment.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lucent {
namespace {

// 0 below edge0, 1 above edge1, a smooth step between: the soft edge of a softbox.
double smoothstep(double edge0, double edge1, double x) {
  const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

// A strip softbox centred at azimuth `centre` (radians), `halfWidth` wide each side, from the
// horizon to `top` in elevation (radians).
double strip(double azimuth, double elevation, double centre, double halfWidth, double top) {
  const double offset = std::remainder(azimuth - centre, 2 * std::numbers::pi);
  return smoothstep(-halfWidth - 0.04, -halfWidth + 0.04, offset) * smoothstep(-halfWidth - 0.04, -halfWidth + 0.04, -offset) *
         smoothstep(-0.05, 0.0, elevation) * smoothstep(-top - 0.04, -top + 0.04, -elevation);
}

}  // namespace

glm::dvec3 studioRadiance(const glm::dvec3& d) {
  const double elevation = std::asin(std::clamp(d.y, -1.0, 1.0));
  const double azimuth = std::atan2(d.x, d.z);  // from +Z towards +X, as the framing camera's
  const double floor = 0.06, horizon = 0.18, ceiling = 0.28;
  double radiance = elevation < 0 ? glm::mix(horizon, floor, smoothstep(0.0, 0.35, -elevation))
                                  : glm::mix(horizon, ceiling, smoothstep(0.0, 1.2, elevation));
  radiance += 2.0 * smoothstep(std::cos(0.55), std::cos(0.45), d.y);  // the overhead softbox, ~30 degrees across
  radiance += 1.25 * strip(azimuth, elevation, 60 * std::numbers::pi / 180, 0.14, 0.9);
  radiance += 0.75 * strip(azimuth, elevation, -120 * std::numbers::pi / 180, 0.14, 0.9);
  return glm::dvec3(radiance);
}

const EquirectImage& studioEnvironment() {
  static const EquirectImage image = [] {
    EquirectImage e = makeEquirect(256, 128);
    for (int y = 0; y < e.height; ++y)
      for (int x = 0; x < e.width; ++x) e.at(x, y) = glm::vec3(studioRadiance(texelDirection(e, x, y)));
    return e;
  }();
  return image;
}

}  // namespace lucent
