#include "bake_mesh.h"

#include <algorithm>
#include <cmath>

#include "core/content_hash.h"

namespace lucent::bake {

std::string geometryHash(const Mesh& mesh) {
  Sha256 h;
  auto add = [&](const auto& v) {
    const uint64_t n = v.size();
    h.update(&n, sizeof n);
    h.update(v.data(), v.size() * sizeof(v[0]));
  };
  add(mesh.positions);
  add(mesh.normals);
  add(mesh.uvs);
  add(mesh.indices);
  for (const MeshPrimitive& p : mesh.primitives) {
    const int32_t fields[4] = {static_cast<int32_t>(p.firstIndex), static_cast<int32_t>(p.indexCount), p.material, p.hasUv};
    h.update(fields, sizeof fields);
  }
  return h.hex();
}

double boundingRadius(const Mesh& mesh) {
  if (mesh.positions.empty()) return 0;
  glm::dvec3 lo(mesh.positions[0]), hi(mesh.positions[0]);
  for (const glm::vec3& p : mesh.positions) {
    lo = glm::min(lo, glm::dvec3(p));
    hi = glm::max(hi, glm::dvec3(p));
  }
  const glm::dvec3 centre = 0.5 * (lo + hi);
  double r2 = 0;
  for (const glm::vec3& p : mesh.positions) {
    const glm::dvec3 d = glm::dvec3(p) - centre;
    r2 = std::max(r2, glm::dot(d, d));
  }
  return std::sqrt(r2);
}

}  // namespace lucent::bake
