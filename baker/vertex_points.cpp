#include "vertex_points.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>

namespace lucent::bake {
namespace {

struct PositionKey {
  uint32_t bits[3];
  bool operator==(const PositionKey& o) const { return std::memcmp(bits, o.bits, sizeof bits) == 0; }
};
struct PositionHash {
  size_t operator()(const PositionKey& k) const {
    return (size_t(k.bits[0]) * 73856093u) ^ (size_t(k.bits[1]) * 19349663u) ^ (size_t(k.bits[2]) * 83492791u);
  }
};

PositionKey keyOf(glm::vec3 p) {
  p += glm::vec3(0.0f);  // -0 and +0 weld
  PositionKey k;
  std::memcpy(k.bits, &p, sizeof k.bits);
  return k;
}

}  // namespace

VertexPoints weldVertexPoints(const Mesh& mesh, int material) {
  VertexPoints out;
  out.vertexPoint.assign(mesh.positions.size(), -1);
  std::unordered_map<PositionKey, int32_t, PositionHash> byPosition;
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
          auto [it, added] = byPosition.try_emplace(keyOf(mesh.positions[vi]), static_cast<int32_t>(out.points.size()));
          point = it->second;
          if (added) {
            const glm::vec3 p = mesh.positions[vi];
            out.points.push_back({p, glm::vec3(0), std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}),
                                  static_cast<uint32_t>(point)});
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
