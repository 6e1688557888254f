#include "gpu/shadow_views.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "gpu_interface.h"

namespace lucent {
namespace {

// The widest single perspective view, as a half angle: wider, a cube's six faces spend their
// texels more evenly than one view does.
const double kMaxHalfAngle = glm::radians(60.0);

// Every view reaches four texels past what it must cover, so that the PCF filter's taps at
// its edge (2.5 texels out) read texels of the map (shadows.glsl).
double withBorder(double halfExtent, int resolution) { return halfExtent * resolution / (resolution - 8.0); }

glm::dvec3 upFor(glm::dvec3 forward) { return std::abs(forward.y) < 0.99 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0); }

std::array<glm::dvec3, 8> corners(const Bounds& b) {
  std::array<glm::dvec3, 8> c;
  for (int i = 0; i < 8; ++i) c[i] = {i & 1 ? b.max.x : b.min.x, i & 2 ? b.max.y : b.min.y, i & 4 ? b.max.z : b.min.z};
  return c;
}

ShadowView view(const glm::dmat4& projection, const glm::dmat4& view, double texel, bool perspective) {
  return {projection * view, texel, perspective};
}

// Directional: orthographic along the light, square, the box's corners inside it.
ShadowView directionalView(const Light& light, const Bounds& bounds, int resolution) {
  const glm::dvec3 d = light.direction;
  const glm::dmat4 lookAt = glm::lookAt(bounds.center - d * (2 * bounds.radius), bounds.center, upFor(d));
  glm::dvec3 lo(1e300), hi(-1e300);
  for (const glm::dvec3& c : corners(bounds)) {
    const glm::dvec3 v(lookAt * glm::dvec4(c, 1));
    lo = glm::min(lo, v);
    hi = glm::max(hi, v);
  }
  const glm::dvec2 centre = (glm::dvec2(lo) + glm::dvec2(hi)) * 0.5;
  const double half = withBorder(std::max(std::max(hi.x - lo.x, hi.y - lo.y) * 0.5, 1e-6 * bounds.radius), resolution);
  const double margin = 0.01 * (hi.z - lo.z) + 1e-6 * bounds.radius;
  const double nearDistance = -hi.z - margin, farDistance = -lo.z + margin;
  // Reversed Z: the far plane maps to 0, the near one to 1.
  const glm::dmat4 ortho = glm::orthoRH_ZO(centre.x - half, centre.x + half, centre.y - half, centre.y + half, farDistance, nearDistance);
  return view(ortho, lookAt, 2 * half / resolution, false);
}

// A perspective view from the light towards `forward`, of half angle atan(tanHalf) and
// square, reaching from `nearDistance` to `farDistance`.
ShadowView perspectiveView(glm::dvec3 eye, glm::dvec3 forward, double tanHalf, double nearDistance, double farDistance, int resolution) {
  const double t = withBorder(tanHalf, resolution);
  const glm::dmat4 projection = glm::perspectiveRH_ZO(2 * std::atan(t), 1.0, farDistance, nearDistance);
  return view(projection, glm::lookAt(eye, eye + forward, upFor(forward)), 2 * t / resolution, true);
}

// Whether a light's range window (shading.md L2) reaches the bounding sphere.
bool reaches(const Light& light, const Bounds& bounds) {
  if (light.type == LightType::Directional || light.range <= 0) return true;
  return glm::length(light.position - bounds.center) - bounds.radius < light.range;
}

std::vector<ShadowView> viewsOf(const Light& light, const Bounds& bounds, int resolution) {
  if (light.type == LightType::Directional) return {directionalView(light, bounds, resolution)};
  const glm::dvec3 toCentre = bounds.center - light.position;
  const double distance = glm::length(toCentre);
  const double R = bounds.radius;
  const double farDistance = distance + R;
  // Outside the sphere, with room: one view that just holds it.
  if (distance > R * 1.001 && std::asin(R / distance) <= kMaxHalfAngle) {
    const double tanHalf = R / std::sqrt(distance * distance - R * R);
    return {perspectiveView(light.position, toCentre / distance, tanHalf, std::max(distance - R, 1e-4 * R), farDistance, resolution)};
  }
  const double nearDistance = 1e-4 * R;
  if (light.type == LightType::Spot && light.cosOuter >= std::cos(kMaxHalfAngle)) {
    const double tanHalf = std::sqrt(std::max(1 - light.cosOuter * light.cosOuter, 0.0)) / light.cosOuter;
    return {perspectiveView(light.position, light.direction, tanHalf, nearDistance, farDistance, resolution)};
  }
  // A cube about the light: +X, -X, +Y, -Y, +Z, -Z, as shadows.glsl picks them.
  std::vector<ShadowView> faces;
  for (const glm::dvec3 axis :
       {glm::dvec3(1, 0, 0), glm::dvec3(-1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, 1), glm::dvec3(0, 0, -1)})
    faces.push_back(perspectiveView(light.position, axis, 1.0, nearDistance, farDistance, resolution));
  return faces;
}

}  // namespace

int maxShadowViews(int resolution) {
  const uint64_t mapBytes = uint64_t(resolution) * resolution * 4;  // D32
  return static_cast<int>(std::min<uint64_t>(gpu::MAX_SHADOW_VIEWS, kShadowMapBudgetBytes / mapBytes));
}

ShadowViews shadowViews(const std::vector<Light>& lights, const Bounds& bounds, int resolution, int maxViews) {
  ShadowViews out;
  out.lights.resize(lights.size());
  for (size_t k = 0; k < lights.size(); ++k) {
    if (!lights[k].castShadows || !reaches(lights[k], bounds)) continue;
    std::vector<ShadowView> views = viewsOf(lights[k], bounds, resolution);
    if (out.views.size() + views.size() > static_cast<size_t>(maxViews)) {
      ++out.lightsLeftUnshadowed;
      continue;
    }
    out.lights[k] = {static_cast<int>(out.views.size()), static_cast<int>(views.size())};
    out.views.insert(out.views.end(), views.begin(), views.end());
  }
  return out;
}

}  // namespace lucent
