#include "gltf/skinning.h"

#include <glm/gtc/type_ptr.hpp>

#include "core/checked_math.h"
#include "core/error.h"

namespace lucent {

std::vector<glm::dmat4> jointMatrices(const tinygltf::Model& g, int skin, const AccessorReader& accessors,
                                      const std::function<glm::dmat4(int node)>& world, const ChargeBytes& charge,
                                      const std::string& name) {
  const std::string at = "/skins/" + std::to_string(skin);
  if (skin < 0 || skin >= static_cast<int>(g.skins.size())) throw InputError(name + ": " + at, "skin index out of range");
  const tinygltf::Skin& s = g.skins[skin];
  charge(checkedMul(s.joints.size(), sizeof(glm::dmat4)), at + "/joints");  // 128 bytes a joint the file names in 2
  std::vector<float> inverseBind;
  if (s.inverseBindMatrices >= 0) {
    const tinygltf::Accessor& a = accessors.accessor(s.inverseBindMatrices, at + "/inverseBindMatrices");
    if (a.type != TINYGLTF_TYPE_MAT4 || a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || a.count < s.joints.size())
      throw InputError(name + ": " + at + "/inverseBindMatrices",
                       "must be float MAT4s, one a joint (" + std::to_string(s.joints.size()) + ")");
    charge(checkedMul(a.count, 16 * sizeof(float)), at + "/inverseBindMatrices");
    inverseBind = accessors.readFloats(s.inverseBindMatrices, 16, at + "/inverseBindMatrices");
  }
  std::vector<glm::dmat4> joints(s.joints.size());
  for (size_t j = 0; j < s.joints.size(); ++j) {
    const int node = s.joints[j];
    if (node < 0 || node >= static_cast<int>(g.nodes.size()))
      throw InputError(name + ": " + at + "/joints/" + std::to_string(j), "node index out of range");
    const glm::dmat4 bind = inverseBind.empty() ? glm::dmat4(1.0) : glm::dmat4(glm::make_mat4(&inverseBind[j * 16]));
    joints[j] = world(node) * bind;
  }
  return joints;
}

void skinVertices(VertexAttributes& a, const tinygltf::Primitive& p, const std::vector<glm::dmat4>& joints, const AccessorReader& accessors,
                  const std::string& name, const std::string& at) {
  std::vector<glm::dmat4> skinned(a.count, glm::dmat4(0.0));
  std::vector<double> total(a.count, 0.0);
  for (int set = 0; set < 2; ++set) {
    const auto jointsIt = p.attributes.find(kSkinAttributes[2 * set]), weightsIt = p.attributes.find(kSkinAttributes[2 * set + 1]);
    if (jointsIt == p.attributes.end() || weightsIt == p.attributes.end()) continue;
    const std::string jointsAt = at + "/attributes/" + kSkinAttributes[2 * set],
                      weightsAt = at + "/attributes/" + kSkinAttributes[2 * set + 1];
    const tinygltf::Accessor& ja = accessors.accessor(jointsIt->second, jointsAt);
    if (ja.type != TINYGLTF_TYPE_VEC4 || ja.normalized ||
        (ja.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && ja.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT))
      throw InputError(name + ": " + jointsAt, "must be VEC4 unsigned bytes or shorts (joint indices)");
    if (ja.count != a.count) throw InputError(name + ": " + jointsAt, "count differs from POSITION's");
    if (accessors.accessor(weightsIt->second, weightsAt).count != a.count)
      throw InputError(name + ": " + weightsAt, "count differs from POSITION's");
    const std::vector<float> index = accessors.readFloats(jointsIt->second, 4, jointsAt);
    const std::vector<float> weight = accessors.readFloats(weightsIt->second, 4, weightsAt);
    for (size_t i = 0; i < a.count; ++i)
      for (int k = 0; k < 4; ++k) {
        const double w = weight[i * 4 + k];
        if (!(w > 0)) continue;  // negative or NaN weights move nothing
        const float j = index[i * 4 + k];
        if (!(j >= 0 && j < static_cast<float>(joints.size())))
          throw InputError(name + ": " + jointsAt, "vertex " + std::to_string(i) + " names joint " +
                                                       std::to_string(static_cast<int64_t>(j)) + "; the skin has " +
                                                       std::to_string(joints.size()));
        skinned[i] += w * joints[static_cast<size_t>(j)];
        total[i] += w;
      }
  }
  for (size_t i = 0; i < a.count; ++i) {
    if (!(total[i] > 0) || !std::isfinite(total[i])) continue;
    const glm::dmat4 s = skinned[i] / total[i];
    const glm::dvec3 p3 = glm::dvec3(s * glm::dvec4(a.position[i * 3], a.position[i * 3 + 1], a.position[i * 3 + 2], 1.0));
    for (int c = 0; c < 3; ++c) a.position[i * 3 + c] = static_cast<float>(p3[c]);
    if (!a.normal.empty()) {
      const glm::dvec3 n =
          glm::transpose(glm::inverse(glm::dmat3(s))) * glm::dvec3(a.normal[i * 3], a.normal[i * 3 + 1], a.normal[i * 3 + 2]);
      for (int c = 0; c < 3; ++c) a.normal[i * 3 + c] = static_cast<float>(n[c]);
    }
    if (!a.tangent.empty()) {
      const glm::dvec3 t = glm::dmat3(s) * glm::dvec3(a.tangent[i * 4], a.tangent[i * 4 + 1], a.tangent[i * 4 + 2]);
      for (int c = 0; c < 3; ++c) a.tangent[i * 4 + c] = static_cast<float>(t[c]);
    }
  }
}

}  // namespace lucent
