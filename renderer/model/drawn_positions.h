#pragma once
// DrawnPositions: a model's drawn points in world space, for its bounds and a camera's framing:
// each vertex that a triangle, a line or a point uses, once for each instance that places it
// (Model::instances). Built once from the model; forEach passes over them without keeping any.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "model/model.h"

namespace lucent {

class DrawnPositions {
 public:
  explicit DrawnPositions(const Model& model);

  template <class Visit>
  void forEach(Visit visit) const {
    for (const Placed& placed : placed_)
      for (uint32_t k : placed.instances) {
        const glm::dmat4 world(model_.instances[k].world);
        for (uint32_t v : placed.vertices) visit(glm::dvec3(world * glm::dvec4(glm::dvec3(model_.vertices[v].position), 1.0)));
      }
    for (uint32_t v : pointAndLineVertices_) visit(glm::dvec3(model_.pointsAndLines.vertices[v].position));
  }

 private:
  // The distinct vertices of one range of Model::indices, and every instance that draws it.
  struct Placed {
    std::vector<uint32_t> vertices, instances;
  };
  const Model& model_;
  std::vector<Placed> placed_;
  std::vector<uint32_t> pointAndLineVertices_;  // in PointsAndLines::vertices, world space
};

// Model::bounds from the drawn positions: the bounding box's centre, and the radius to the
// farthest of them (a model of one point gets a radius a millionth of its distance from the
// origin, and at least 1e-6).
void updateBounds(Model& model);

}  // namespace lucent
