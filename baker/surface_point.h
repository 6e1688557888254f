#pragma once
// A point on the surface where the thickness is estimated: a texel centre (texture mode)
// or a welded vertex (vertex mode).
#include <cstdint>

#include <glm/glm.hpp>

namespace lucent::bake {

struct SurfacePoint {
  glm::vec3 position;
  glm::vec3 normal;     // unit, outward
  float magnitude = 0;  // largest |coordinate| of the point and its triangle: scales the ray offset
  uint32_t key = 0;     // texel or vertex index: seeds the point's directions
};

}  // namespace lucent::bake
