#pragma once
// Welding by exact position: two vertices are one point when their coordinates are the
// same floats (-0 and +0 included), and only then. Vertex mode shares a value across a UV
// or normal seam this way; the closed-mesh test counts edges between welded vertices.
#include <cstdint>
#include <cstring>
#include <unordered_map>

#include <glm/glm.hpp>

namespace lucent::bake {

struct PositionKey {
  uint32_t bits[3];
  bool operator==(const PositionKey& o) const { return std::memcmp(bits, o.bits, sizeof bits) == 0; }
};

struct PositionHash {
  size_t operator()(const PositionKey& k) const {
    return (size_t(k.bits[0]) * 73856093u) ^ (size_t(k.bits[1]) * 19349663u) ^ (size_t(k.bits[2]) * 83492791u);
  }
};

inline PositionKey positionKey(glm::vec3 p) {
  p += glm::vec3(0.0f);  // -0 and +0 weld
  PositionKey k;
  std::memcpy(k.bits, &p, sizeof k.bits);
  return k;
}

// A position -> index map that hands out indices in the order positions are first seen.
template <typename Index>
using PositionIndex = std::unordered_map<PositionKey, Index, PositionHash>;

}  // namespace lucent::bake
