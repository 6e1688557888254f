#include "renderer/reference_animation.h"

#include <cstring>
#include <stdexcept>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "gltf/glb_container.h"

namespace lucent::test {
namespace {

using nlohmann::json;

// Accessor `index` as doubles, `comps` an element (VEC3 3, MAT4 16, ...).
std::vector<double> readAccessor(const ReferenceGltf& g, int index) {
  const json& a = g.json["accessors"][index];
  const json& view = g.json["bufferViews"][a["bufferView"].get<int>()];
  const std::string type = a["type"];
  const size_t comps = type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3 : type == "VEC4" ? 4 : 16;
  const int componentType = a["componentType"];
  const size_t size = componentType == 5126 ? 4 : componentType == 5123 ? 2 : 1;
  const bool normalized = a.value("normalized", false);
  const size_t stride = view.value("byteStride", 0) ? view.value("byteStride", 0) : comps * size;
  const size_t start = view.value("byteOffset", 0) + a.value("byteOffset", 0);
  std::vector<double> out;
  for (size_t i = 0; i < a["count"].get<size_t>(); ++i)
    for (size_t c = 0; c < comps; ++c) {
      const uint8_t* p = g.bin.data() + start + i * stride + c * size;
      if (componentType == 5126) {
        float f;
        std::memcpy(&f, p, 4);
        out.push_back(f);
      } else if (componentType == 5123) {
        uint16_t u;
        std::memcpy(&u, p, 2);
        out.push_back(normalized ? u / 65535.0 : u);
      } else if (componentType == 5121) {
        out.push_back(normalized ? *p / 255.0 : *p);
      } else {
        throw std::runtime_error("reference: component type " + std::to_string(componentType));
      }
    }
  return out;
}

// Sampler `s` of animation `a` at `time`: `width` values.
std::vector<double> sample(const ReferenceGltf& g, const json& animation, int s, double time, size_t width, bool rotation) {
  const json& sampler = animation["samplers"][s];
  const std::vector<double> times = readAccessor(g, sampler["input"]);
  const std::vector<double> values = readAccessor(g, sampler["output"]);
  const std::string interpolation = sampler.value("interpolation", "LINEAR");
  const bool cubic = interpolation == "CUBICSPLINE";
  auto value = [&](size_t k, size_t part) {
    const size_t at = cubic ? (3 * k + part) * width : k * width;
    return std::vector<double>(values.begin() + at, values.begin() + at + width);
  };
  if (time <= times.front()) return value(0, 1);
  if (time >= times.back()) return value(times.size() - 1, 1);
  size_t k = 0;
  while (times[k + 1] <= time) ++k;
  const double td = times[k + 1] - times[k], t = (time - times[k]) / td;
  if (interpolation == "STEP") return value(k, 1);
  const std::vector<double> a = value(k, 1), b = value(k + 1, 1);
  std::vector<double> out(width);
  if (!cubic && rotation) {
    const glm::dquat q = glm::slerp(glm::dquat(a[3], a[0], a[1], a[2]), glm::dquat(b[3], b[0], b[1], b[2]), t);
    return {q.x, q.y, q.z, q.w};
  }
  const std::vector<double> outTangent = cubic ? value(k, 2) : a, inTangent = cubic ? value(k + 1, 0) : b;
  for (size_t c = 0; c < width; ++c)
    out[c] = cubic ? (2 * t * t * t - 3 * t * t + 1) * a[c] + (t * t * t - 2 * t * t + t) * td * outTangent[c] +
                         (-2 * t * t * t + 3 * t * t) * b[c] + (t * t * t - t * t) * td * inTangent[c]
                   : a[c] + t * (b[c] - a[c]);
  return out;
}

struct Pose {
  const ReferenceGltf& g;
  std::optional<std::pair<int, double>> clipTime;

  // The channels of the clip that target `node`'s `path`, evaluated; nullopt if none.
  std::optional<std::vector<double>> animated(int node, const std::string& path, size_t width) const {
    if (!clipTime) return std::nullopt;
    const json& animation = g.json["animations"][clipTime->first];
    std::optional<std::vector<double>> v;
    for (const json& c : animation["channels"])
      if (c["target"].value("node", -1) == node && c["target"]["path"] == path)
        v = sample(g, animation, c["sampler"], clipTime->second, width, path == "rotation");
    return v;
  }

  glm::dmat4 local(int n) const {
    const json& node = g.json["nodes"][n];
    if (node.contains("matrix")) {
      std::vector<double> m = node["matrix"];
      return glm::make_mat4(m.data());
    }
    std::vector<double> t = node.value("translation", std::vector<double>{0, 0, 0});
    std::vector<double> r = node.value("rotation", std::vector<double>{0, 0, 0, 1});
    std::vector<double> s = node.value("scale", std::vector<double>{1, 1, 1});
    if (auto v = animated(n, "translation", 3)) t = *v;
    if (auto v = animated(n, "rotation", 4)) r = *v;
    if (auto v = animated(n, "scale", 3)) s = *v;
    const glm::dquat q = glm::normalize(glm::dquat(r[3], r[0], r[1], r[2]));
    return glm::translate(glm::dmat4(1), glm::dvec3(t[0], t[1], t[2])) * glm::mat4_cast(q) *
           glm::scale(glm::dmat4(1), glm::dvec3(s[0], s[1], s[2]));
  }

  glm::dmat4 world(int n) const {
    const json& nodes = g.json["nodes"];
    for (size_t p = 0; p < nodes.size(); ++p)
      for (int c : nodes[p].value("children", std::vector<int>{}))
        if (c == n) return world(static_cast<int>(p)) * local(n);
    return local(n);
  }
};

}  // namespace

ReferenceGltf readReferenceGlb(const std::vector<uint8_t>& glb) {
  const GlbChunks chunks = checkedGlbChunks(glb, "reference.glb");
  return {json::parse(chunks.json), std::vector<uint8_t>(chunks.bin, chunks.bin + chunks.binSize)};
}

std::vector<glm::dvec3> referencePositions(const ReferenceGltf& g, int n, int primitive,
                                           const std::optional<std::pair<int, double>>& clipTime) {
  const Pose pose{g, clipTime};
  const json& node = g.json["nodes"][n];
  const json& mesh = g.json["meshes"][node["mesh"].get<int>()];
  const json& p = mesh["primitives"][primitive];
  const std::vector<double> position = readAccessor(g, p["attributes"]["POSITION"]);
  const size_t count = position.size() / 3;
  std::vector<glm::dvec3> out(count);
  for (size_t i = 0; i < count; ++i) out[i] = {position[3 * i], position[3 * i + 1], position[3 * i + 2]};

  const size_t targets = p.value("targets", json::array()).size();
  std::vector<double> weights = mesh.value("weights", std::vector<double>(targets, 0.0));
  if (node.contains("weights")) weights = node["weights"].get<std::vector<double>>();
  if (auto w = pose.animated(n, "weights", targets)) weights = *w;
  for (size_t k = 0; k < targets; ++k) {
    if (!p["targets"][k].contains("POSITION")) continue;
    const std::vector<double> delta = readAccessor(g, p["targets"][k]["POSITION"]);
    for (size_t i = 0; i < count; ++i) out[i] += weights[k] * glm::dvec3(delta[3 * i], delta[3 * i + 1], delta[3 * i + 2]);
  }

  if (!node.contains("skin")) {
    const glm::dmat4 w = pose.world(n);
    for (glm::dvec3& v : out) v = glm::dvec3(w * glm::dvec4(v, 1));
    return out;
  }
  const json& skin = g.json["skins"][node["skin"].get<int>()];
  const std::vector<int> joints = skin["joints"];
  const std::vector<double> inverseBind = readAccessor(g, skin["inverseBindMatrices"]);
  std::vector<glm::dmat4> jointMatrix;
  for (size_t j = 0; j < joints.size(); ++j) jointMatrix.push_back(pose.world(joints[j]) * glm::make_mat4(&inverseBind[16 * j]));
  std::vector<glm::dvec3> skinned(count, glm::dvec3(0));
  std::vector<double> total(count, 0.0);
  for (int set = 0; set < 2; ++set) {
    const std::string suffix = std::to_string(set);
    if (!p["attributes"].contains("JOINTS_" + suffix)) continue;
    const std::vector<double> index = readAccessor(g, p["attributes"]["JOINTS_" + suffix]);
    const std::vector<double> weight = readAccessor(g, p["attributes"]["WEIGHTS_" + suffix]);
    for (size_t i = 0; i < count; ++i)
      for (int k = 0; k < 4; ++k) {
        skinned[i] += weight[4 * i + k] * glm::dvec3(jointMatrix[static_cast<size_t>(index[4 * i + k])] * glm::dvec4(out[i], 1));
        total[i] += weight[4 * i + k];
      }
  }
  for (size_t i = 0; i < count; ++i) out[i] = skinned[i] / total[i];
  return out;
}

}  // namespace lucent::test
