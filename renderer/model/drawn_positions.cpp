#include "model/drawn_positions.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <span>
#include <utility>

namespace lucent {
namespace {

// The distinct values among `indices`, in the order first seen: `mark` holds, by vertex, the
// last pass that took it, and this pass is `pass`.
std::vector<uint32_t> distinct(std::span<const uint32_t> indices, std::vector<uint32_t>& mark, uint32_t pass) {
  std::vector<uint32_t> out;
  for (uint32_t v : indices)
    if (mark[v] != pass) {
      mark[v] = pass;
      out.push_back(v);
    }
  return out;
}

}  // namespace

DrawnPositions::DrawnPositions(const Model& model) : model_(model) {
  std::map<std::pair<uint32_t, uint32_t>, size_t> byIndices;  // (first index, count) -> in placed_
  std::vector<uint32_t> mark(model.vertices.size(), UINT32_MAX);
  for (const Primitive& p : model.primitives) {
    const auto [it, fresh] = byIndices.try_emplace({p.firstIndex, p.indexCount}, placed_.size());
    if (fresh) {
      const auto indices = std::span(model.indices).subspan(p.firstIndex, p.indexCount);
      placed_.push_back({distinct(indices, mark, static_cast<uint32_t>(placed_.size())), {}});
    }
    for (uint32_t k = p.firstInstance; k < p.firstInstance + p.instanceCount; ++k) placed_[it->second].instances.push_back(k);
  }
  std::vector<uint32_t> pointAndLineMark(model.pointsAndLines.vertices.size(), UINT32_MAX);
  pointAndLineVertices_ = distinct(model.pointsAndLines.indices, pointAndLineMark, 0);
}

void updateBounds(Model& model) {
  const DrawnPositions drawn(model);
  Bounds& b = model.bounds;
  b.min = glm::dvec3(std::numeric_limits<double>::max());
  b.max = -b.min;
  drawn.forEach([&](glm::dvec3 p) {
    b.min = glm::min(b.min, p);
    b.max = glm::max(b.max, p);
  });
  b.center = 0.5 * (b.min + b.max);
  double r2 = 0;
  drawn.forEach([&](glm::dvec3 p) { r2 = std::max(r2, glm::dot(p - b.center, p - b.center)); });
  b.radius = std::sqrt(r2);
  if (!(b.radius > 0)) b.radius = std::max(1e-6, glm::length(b.center) * 1e-6);
}

}  // namespace lucent
