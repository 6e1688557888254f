#pragma once
// Vertex mode: one surface point per distinct position among a material's vertices, so
// that vertices split at a UV or normal seam share one value and the seam stays invisible.
#include <cstdint>
#include <vector>

#include "bake_mesh.h"
#include "surface_point.h"

namespace lucent::bake {

struct VertexPoints {
  std::vector<SurfacePoint> points;  // key = index of the welded point
  std::vector<int32_t> vertexPoint;  // per mesh vertex: its point, -1 if the material does not use it
};

VertexPoints weldVertexPoints(const Mesh& mesh, int material);

}  // namespace lucent::bake
