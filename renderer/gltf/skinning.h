#pragma once
// Skins (glTF 2.0 section 3.7.3): vertices moved by up to eight joints each (JOINTS_0 and
// WEIGHTS_0, then JOINTS_1 and WEIGHTS_1), to where the joints' nodes are posed.
#include <functional>
#include <string>
#include <vector>

#include <tiny_gltf.h>
#include <glm/glm.hpp>

#include "gltf/accessor_reader.h"
#include "gltf/animation_pose.h"
#include "gltf/vertex_attributes.h"

namespace lucent {

// The influence attributes a skinned primitive reads, in pairs of joints and weights.
inline constexpr const char* kSkinAttributes[] = {"JOINTS_0", "WEIGHTS_0", "JOINTS_1", "WEIGHTS_1"};

// Skin `skin`'s joint matrices: each joint node's world transform (`world`) times its inverse
// bind matrix (identity without inverseBindMatrices), charged before the matrices are read.
std::vector<glm::dmat4> jointMatrices(const tinygltf::Model& gltf, int skin, const AccessorReader& accessors,
                                      const std::function<glm::dmat4(int node)>& world, const ChargeBytes& charge, const std::string& name);

// `a` moved by the primitive's joints: each vertex by the weighted sum S = sum_i w_i J_i of its
// joints' matrices (the weights divided by their sum, so that quantised weights that miss 1
// do not shrink it), its normal by S's inverse transpose and its tangent by S. A vertex whose
// weights are all 0 is left where the mesh puts it. Joint indices are checked against the skin.
void skinVertices(VertexAttributes& a, const tinygltf::Primitive& p, const std::vector<glm::dmat4>& joints, const AccessorReader& accessors,
                  const std::string& name, const std::string& at);

}  // namespace lucent
