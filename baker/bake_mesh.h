#pragma once
// The plain mesh data a bake reads: world-space positions and normals per vertex, the
// first UV set, triangle indices, and which material each index range draws. Every
// triangle of the mesh occludes; only a material's own triangles are baked.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace lucent::bake {

struct MeshPrimitive {
  uint32_t firstIndex = 0, indexCount = 0;
  int material = 0;
  bool hasUv = false;  // TEXCOORD_0 present
};

struct Mesh {
  std::vector<glm::vec3> positions, normals;  // normals may be zero-length (the baker falls back to the face normal)
  std::vector<glm::vec2> uvs;                 // parallel to positions; zero where a primitive has none
  std::vector<uint32_t> indices;
  std::vector<MeshPrimitive> primitives;
  size_t triangleCount() const { return indices.size() / 3; }
};

// SHA-256 (hex) of everything a bake reads from the mesh: the cache key's geometry part.
std::string geometryHash(const Mesh& mesh);

// Radius of the bounding sphere about the centre of the bounding box.
double boundingRadius(const Mesh& mesh);

}  // namespace lucent::bake
