#pragma once
// ShadowViews: where the shadow maps of a frame look (shading.md S1). Each light that casts
// gets views fitted to the model's bounds as the light sees them, so that every texel of its
// maps covers the model and none is spent on empty space:
// - directional: one orthographic view, the bounding box's corners fitted in the light's frame;
// - point and spot outside the bounding sphere: one perspective view aimed at the sphere,
//   as wide as the sphere appears from the light;
// - a spot inside it: one view along its cone (outer angle up to 60 degrees); a point inside
//   it, or a wider spot: six, the faces of a cube.
// Views are reversed Z, as the G-buffer: a map's texel holds its nearest caster's depth, larger nearer.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "model/model.h"
#include "scene/resolved_scene.h"

namespace lucent {

// One shadow map's view.
struct ShadowView {
  glm::dmat4 viewProjection;  // world to the map's clip space, reversed Z
  double texel = 0;           // a texel's size in world units: at unit distance from the light when perspective
  bool perspective = false;
  // The texel's size at p, a point the view sees; `light` is the light's position.
  double texelAt(glm::dvec3 p, glm::dvec3 light) const { return perspective ? texel * glm::length(p - light) : texel; }
};

struct ShadowViews {
  std::vector<ShadowView> views;  // one layer of the shadow maps each
  struct Range {
    int first = -1;  // -1: the light casts no shadow
    int count = 0;   // 1 or 6
  };
  std::vector<Range> lights;          // by light, parallel to ResolvedScene::lights
  uint32_t lightsLeftUnshadowed = 0;  // lights that cast but found no room in `maxViews`
  bool empty() const { return views.empty(); }
};

// The views of every light whose castShadows is set and that reaches the bounds, in the
// lights' order, until `maxViews` are taken (limits.md). `resolution`: texels on a side of a map.
ShadowViews shadowViews(const std::vector<Light>& lights, const Bounds& bounds, int resolution, int maxViews);

// Views a frame may have at `resolution`: MAX_SHADOW_VIEWS (shaders/gpu_interface.h), fewer
// where their maps would pass kShadowMapBudgetBytes.
inline constexpr uint64_t kShadowMapBudgetBytes = uint64_t(256) << 20;
int maxShadowViews(int resolution);

}  // namespace lucent
