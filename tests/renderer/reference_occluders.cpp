#include "reference_occluders.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lucent::reference {
namespace {

constexpr int kLeafTriangles = 8;
constexpr double kNormalOffsetTexels = 1.5;  // shading.md S3

glm::dvec3 centroid(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) { return (a + b + c) / 3.0; }

// Whether the ray meets the box within (tMin, tMax) (the slab test).
bool meetsBox(glm::dvec3 lo, glm::dvec3 hi, glm::dvec3 o, glm::dvec3 inverse, double tMin, double tMax) {
  for (int axis = 0; axis < 3; ++axis) {
    double t0 = (lo[axis] - o[axis]) * inverse[axis], t1 = (hi[axis] - o[axis]) * inverse[axis];
    if (t0 > t1) std::swap(t0, t1);
    if (std::isnan(t0) || std::isnan(t1)) continue;  // parallel to the slab, on its face
    tMin = std::max(tMin, t0);
    tMax = std::min(tMax, t1);
    if (tMin > tMax) return false;
  }
  return true;
}

}  // namespace

Occluders::Occluders(const Model& model, const std::vector<bool>& casts) {
  for (size_t i = 0; i < model.primitives.size(); ++i) {
    if (!casts.empty() && !casts[i]) continue;
    const Primitive& p = model.primitives[i];
    for (uint32_t instance = p.firstInstance; instance < p.firstInstance + p.instanceCount; ++instance) {
      const glm::dmat4 world(model.instances[instance].world);
      auto corner = [&](uint32_t k) { return glm::dvec3(world * glm::dvec4(glm::dvec3(model.vertices[model.indices[k]].position), 1.0)); };
      for (uint32_t k = p.firstIndex; k + 2 < p.firstIndex + p.indexCount; k += 3)
        triangles_.push_back({corner(k), corner(k + 1), corner(k + 2)});
    }
  }
  if (!triangles_.empty()) build(0, static_cast<int>(triangles_.size()));
}

int Occluders::build(int first, int count) {
  Node node;
  node.lo = glm::dvec3(std::numeric_limits<double>::max());
  node.hi = -node.lo;
  for (int i = first; i < first + count; ++i)
    for (const glm::dvec3& v : {triangles_[i].a, triangles_[i].b, triangles_[i].c}) {
      node.lo = glm::min(node.lo, v);
      node.hi = glm::max(node.hi, v);
    }
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back(node);
  if (count <= kLeafTriangles) {
    nodes_[index].first = first;
    nodes_[index].count = count;
    return index;
  }
  const glm::dvec3 extent = node.hi - node.lo;
  const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : extent.y >= extent.z ? 1 : 2;
  const auto begin = triangles_.begin() + first;
  std::nth_element(begin, begin + count / 2, begin + count,
                   [axis](const Triangle& l, const Triangle& r) { return centroid(l.a, l.b, l.c)[axis] < centroid(r.a, r.b, r.c)[axis]; });
  const int left = build(first, count / 2);
  const int right = build(first + count / 2, count - count / 2);
  nodes_[index].left = left;
  nodes_[index].right = right;
  return index;
}

// Möller-Trumbore, both faces.
bool Occluders::hits(const Triangle& t, glm::dvec3 o, glm::dvec3 d, double tMin, double tMax) const {
  const glm::dvec3 e1 = t.b - t.a, e2 = t.c - t.a;
  const glm::dvec3 pv = glm::cross(d, e2);
  const double det = glm::dot(e1, pv);
  if (std::abs(det) < 1e-300) return false;
  const double inv = 1 / det;
  const glm::dvec3 tv = o - t.a;
  const double u = glm::dot(tv, pv) * inv;
  if (u < 0 || u > 1) return false;
  const glm::dvec3 qv = glm::cross(tv, e1);
  const double v = glm::dot(d, qv) * inv;
  if (v < 0 || u + v > 1) return false;
  const double hit = glm::dot(e2, qv) * inv;
  return hit > tMin && hit < tMax;
}

bool Occluders::occluded(glm::dvec3 o, glm::dvec3 d, double tMin, double tMax) const {
  if (nodes_.empty()) return false;
  const glm::dvec3 inverse = 1.0 / d;
  std::vector<int> stack = {0};
  while (!stack.empty()) {
    const Node& n = nodes_[stack.back()];
    stack.pop_back();
    if (!meetsBox(n.lo, n.hi, o, inverse, tMin, tMax)) continue;
    if (n.left < 0) {
      for (int i = n.first; i < n.first + n.count; ++i)
        if (hits(triangles_[i], o, d, tMin, tMax)) return true;
      continue;
    }
    stack.push_back(n.left);
    stack.push_back(n.right);
  }
  return false;
}

double Occluders::visibility(const Light& light, glm::dvec3 p, glm::dvec3 N, double texel) const {
  if (!light.castShadows) return 1;
  const glm::dvec3 q = p + glm::normalize(N) * (kNormalOffsetTexels * texel);
  if (light.type == LightType::Directional) return occluded(q, -light.direction, 0, std::numeric_limits<double>::max()) ? 0 : 1;
  const glm::dvec3 toLight = light.position - q;
  const double distance = glm::length(toLight);
  return distance > 0 && occluded(q, toLight / distance, 0, distance) ? 0 : 1;
}

}  // namespace lucent::reference
