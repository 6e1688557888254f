#include "vertex_points.h"

#include <algorithm>
#include <cmath>

#include "position_key.h"

namespace lucent::bake {

VertexPoints weldVertexPoints(const Mesh& mesh, int material) {
  VertexPoints out;
  out.vertexPoint.assign(mesh.positions.size(), -1);
  PositionIndex<int32_t> byPosition;
  std::vector<glm::dvec3> normalSum, faceSum;  // per point: vertex normals; area-weighted face normals (fallback)
  for (const MeshPrimitive& prim : mesh.primitives) {
    if (prim.material != material) continue;
    for (uint32_t i = prim.firstIndex; i + 2 < prim.firstIndex + prim.indexCount; i += 3) {
      const uint32_t v[3] = {mesh.indices[i], mesh.indices[i + 1], mesh.indices[i + 2]};
      const glm::dvec3 face = glm::cross(glm::dvec3(mesh.positions[v[1]]) - glm::dvec3(mesh.positions[v[0]]),
                                         glm::dvec3(mesh.positions[v[2]]) - glm::dvec3(mesh.positions[v[0]]));
      for (uint32_t vi : v) {
        int32_t& point = out.vertexPoint[vi];
        if (point < 0) {
          auto [it, added] = byPosition.try_emplace(positionKey(mesh.positions[vi]), static_cast<int32_t>(out.points.size()));
          point = it->second;
          if (added) {
            const glm::vec3 p = mesh.positions[vi];
            out.points.push_back({p, glm::vec3(0), std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}), static_cast<uint32_t>(point)});
            normalSum.emplace_back(0.0);
            faceSum.emplace_back(0.0);
          }
          normalSum[point] += glm::dvec3(mesh.normals[vi]);
        }
        faceSum[point] += face;
      }
    }
  }
  for (size_t i = 0; i < out.points.size(); ++i) {
    for (const glm::dvec3& n : {normalSum[i], faceSum[i]}) {
      const double length = glm::length(n);
      if (length > 1e-12 && std::isfinite(length)) {
        out.points[i].normal = glm::vec3(n / length);
        break;
      }
    }
  }
  return out;
}

}  // namespace lucent::bake
