#pragma once
// A second evaluation of glTF animation, skins and morph targets (glTF 2.0 sections 3.7.2.2,
// 3.7.3, 3.11 and Appendix C), written from the specification apart from the loader's
// (gltf/animation_pose, skinning, morph_targets), to hold the loader to. Plain and slow: the
// JSON read with nlohmann, accessors of floats, unsigned bytes and shorts without sparse.
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace lucent::test {

struct ReferenceGltf {
  nlohmann::json json;
  std::vector<uint8_t> bin;  // buffer 0
};

// A GLB's JSON and binary chunk.
ReferenceGltf readReferenceGlb(const std::vector<uint8_t>& glb);

// Where node `node` draws the vertices of its mesh's primitive `primitive`, in world space, in
// animation `clip` at `time` (nullopt: the rest pose): morphed, then skinned by the node's
// skin, else placed by the node's world transform. By the primitive's vertex index.
std::vector<glm::dvec3> referencePositions(const ReferenceGltf& gltf, int node, int primitive,
                                           const std::optional<std::pair<int, double>>& clipTime);

}  // namespace lucent::test
