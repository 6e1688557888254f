#pragma once
// Models made from closed forms rather than files: the built-in demo, and the analytic
// spheres and planes the tests compare against a reference.
#include <memory>
#include <vector>

#include "model/model.h"

namespace lucent {

// A UV sphere, smooth normals, one default material.
std::shared_ptr<Model> sphereModel(glm::dvec3 center, double radius, int segments = 96);

// A square in the plane through `center` with unit normal `normal`, side `size`.
std::shared_ptr<Model> planeModel(glm::dvec3 center, glm::dvec3 normal, double size);

// A box about `center` with half extents `half`, flat face normals, one default material.
std::shared_ptr<Model> boxModel(glm::dvec3 center, glm::dvec3 half);

// The parts' triangles as one primitive of the first part's material.
std::shared_ptr<Model> mergedModel(const std::vector<std::shared_ptr<Model>>& parts);

// The demo: a torus whose tube swells and thins around the ring, with a _THICKNESS vertex
// attribute of exp(-tube radius / r0) (thin parts let light through).
std::shared_ptr<Model> demoModel();

}  // namespace lucent
