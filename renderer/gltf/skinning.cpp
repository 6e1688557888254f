#include "gltf/skinning.h"

#include <cmath>
#include <optional>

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

namespace {

// One pair of JOINTS_n and WEIGHTS_n, read and checked against the vertices.
struct Influences {
  std::vector<float> joint, weight;  // 4 a vertex
  std::string jointsAt;
};

std::optional<Influences> influences(const VertexAttributes& a, const tinygltf::Primitive& p, int set, const AccessorReader& accessors,
                                     const std::string& name, const std::string& at) {
  const char *jointsName = kSkinAttributes[2 * set], *weightsName = kSkinAttributes[2 * set + 1];
  const auto jointsIt = p.attributes.find(jointsName), weightsIt = p.attributes.find(weightsName);
  if (jointsIt == p.attributes.end() || weightsIt == p.attributes.end()) return std::nullopt;
  const std::string jointsAt = at + "/attributes/" + jointsName, weightsAt = at + "/attributes/" + weightsName;
  const tinygltf::Accessor& ja = accessors.accessor(jointsIt->second, jointsAt);
  if (ja.type != TINYGLTF_TYPE_VEC4 || ja.normalized ||
      (ja.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && ja.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT))
    throw InputError(name + ": " + jointsAt, "must be VEC4 unsigned bytes or shorts (joint indices)");
  if (ja.count != a.count) throw InputError(name + ": " + jointsAt, "count differs from POSITION's");
  if (accessors.accessor(weightsIt->second, weightsAt).count != a.count)
    throw InputError(name + ": " + weightsAt, "count differs from POSITION's");
  return Influences{accessors.readFloats(jointsIt->second, 4, jointsAt), accessors.readFloats(weightsIt->second, 4, weightsAt), jointsAt};
}

}  // namespace

void skinVertices(VertexAttributes& a, const tinygltf::Primitive& p, const std::vector<glm::dmat4>& joints, const AccessorReader& accessors,
                  const std::string& name, const std::string& at) {
  std::vector<Influences> sets;
  for (int set = 0; set < 2; ++set)
    if (std::optional<Influences> s = influences(a, p, set, accessors, name, at)) sets.push_back(std::move(*s));
  for (size_t i = 0; i < a.count; ++i) {
    glm::dmat4 sum(0.0);
    double total = 0;
    for (const Influences& s : sets)
      for (int k = 0; k < 4; ++k) {
        const double w = s.weight[i * 4 + k];
        if (!(w > 0)) continue;  // negative or NaN weights move nothing
        const float j = s.joint[i * 4 + k];
        if (!(j >= 0 && j < static_cast<float>(joints.size())))
          throw InputError(name + ": " + s.jointsAt, "vertex " + std::to_string(i) + " names joint " +
                                                         std::to_string(static_cast<int64_t>(j)) + "; the skin has " +
                                                         std::to_string(joints.size()));
        sum += w * joints[static_cast<size_t>(j)];
        total += w;
      }
    if (!(total > 0) || !std::isfinite(total)) continue;
    const glm::dmat4 s = sum / total;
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
