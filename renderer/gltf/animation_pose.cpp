// glTF animation samplers evaluated at one time (glTF 2.0 section 3.11 and Appendix C,
// "Interpolation"): STEP, LINEAR (spherical for rotations) and CUBICSPLINE (Hermite).
#include "gltf/animation_pose.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "core/checked_math.h"
#include "core/error.h"

namespace lucent {

glm::dmat4 NodeTransform::matrix() const {
  return glm::scale(glm::translate(glm::dmat4(1.0), translation) * glm::mat4_cast(glm::normalize(rotation)), scale);
}

namespace {

NodeTransform restTransform(const tinygltf::Node& node) {
  NodeTransform t;
  const std::vector<double>&tr = node.translation, &r = node.rotation, &s = node.scale;
  if (tr.size() == 3) t.translation = {tr[0], tr[1], tr[2]};
  if (r.size() == 4) t.rotation = glm::dquat(r[3], r[0], r[1], r[2]);
  if (s.size() == 3) t.scale = {s[0], s[1], s[2]};
  return t;
}

// How many morph targets mesh `m` has: its first primitive's (glTF requires every primitive
// of a mesh to have as many).
size_t targetCount(const tinygltf::Mesh& m) { return m.primitives.empty() ? 0 : m.primitives[0].targets.size(); }

// One sampler's keyframes: `width` values a keyframe (3 for translation and scale, 4 for a
// rotation, a mesh's target count for weights), each keyframe's in-tangent, value and
// out-tangent where it is a cubic spline.
struct Keyframes {
  std::vector<float> times, values;
  size_t width = 0;
  enum class Interpolation { Step, Linear, CubicSpline } interpolation = Interpolation::Linear;

  // Keyframe k's value (part 1 of 3 for a cubic spline), tangents 0 and 2.
  const float* at(size_t k, int part = 1) const {
    return interpolation == Interpolation::CubicSpline ? &values[(3 * k + part) * width] : &values[k * width];
  }
  std::vector<double> value(size_t k) const { return {at(k), at(k) + width}; }

  // The value at `t`, clamped to the first and last keyframes (Appendix C).
  std::vector<double> evaluate(double t, bool rotation) const {
    const size_t last = times.size() - 1;
    if (t <= times[0]) return value(0);
    if (t >= times[last]) return value(last);
    const size_t k = static_cast<size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
    const double td = double(times[k + 1]) - times[k];
    const double u = (t - times[k]) / td;  // times[k] <= t < times[k + 1]: td > 0
    if (interpolation == Interpolation::Step) return value(k);
    std::vector<double> v(width);
    if (interpolation == Interpolation::Linear && rotation) return slerp(k, u);
    if (interpolation == Interpolation::Linear) {
      for (size_t c = 0; c < width; ++c) v[c] = (1 - u) * at(k)[c] + u * at(k + 1)[c];
      return v;
    }
    // Hermite: p(u) = (2u^3 - 3u^2 + 1) v_k + (u^3 - 2u^2 + u) td b_k + (-2u^3 + 3u^2) v_k+1 + (u^3 - u^2) td a_k+1,
    // b_k the out-tangent of keyframe k and a_k+1 the in-tangent of the next.
    const double u2 = u * u, u3 = u2 * u;
    for (size_t c = 0; c < width; ++c)
      v[c] = (2 * u3 - 3 * u2 + 1) * at(k)[c] + (u3 - 2 * u2 + u) * td * at(k, 2)[c] + (-2 * u3 + 3 * u2) * at(k + 1)[c] +
             (u3 - u2) * td * at(k + 1, 0)[c];
    return v;
  }

  // Spherical linear interpolation of unit quaternions (x, y, z, w), along the shorter arc.
  std::vector<double> slerp(size_t k, double u) const {
    glm::dquat a(at(k)[3], at(k)[0], at(k)[1], at(k)[2]), b(at(k + 1)[3], at(k + 1)[0], at(k + 1)[1], at(k + 1)[2]);
    a = glm::normalize(a), b = glm::normalize(b);
    if (glm::dot(a, b) < 0) b = -b;
    const double d = std::min(1.0, glm::dot(a, b)), angle = std::acos(d);
    const glm::dquat q = angle < 1e-9 ? glm::normalize(a * (1 - u) + b * u)
                                      : a * (std::sin((1 - u) * angle) / std::sin(angle)) + b * (std::sin(u * angle) / std::sin(angle));
    return {q.x, q.y, q.z, q.w};
  }
};

}  // namespace

std::vector<AnimationClip> animationClips(const tinygltf::Model& g) {
  std::vector<AnimationClip> clips;
  for (size_t i = 0; i < g.animations.size(); ++i) {
    const tinygltf::Animation& a = g.animations[i];
    AnimationClip clip{a.name.empty() ? "animation " + std::to_string(i) : a.name, 0, 0};
    bool first = true;
    for (const tinygltf::AnimationSampler& s : a.samplers) {
      if (s.input < 0 || s.input >= static_cast<int>(g.accessors.size())) continue;
      const tinygltf::Accessor& in = g.accessors[s.input];
      if (in.minValues.size() != 1 || in.maxValues.size() != 1) continue;
      clip.start = first ? in.minValues[0] : std::min(clip.start, in.minValues[0]);
      clip.end = first ? in.maxValues[0] : std::max(clip.end, in.maxValues[0]);
      first = false;
    }
    clips.push_back(clip);
  }
  return clips;
}

NodePoses::NodePoses(const tinygltf::Model& gltf, const AccessorReader& accessors, const std::vector<AnimationClip>& clips,
                     const std::optional<AnimationTime>& time, const ChargeBytes& charge, const std::string& name)
    : g_(gltf), accessors_(accessors), name_(name), animated_(gltf.nodes.size()), morphed_(gltf.nodes.size()) {
  if (!time) return;
  if (!std::isfinite(time->time)) throw InputError("/model/animation/time", "must be a finite number of seconds");
  const int clip = clipIndex(clips, *time);
  for (size_t c = 0; c < g_.animations[clip].channels.size(); ++c)
    apply(g_.animations[clip], clip, static_cast<int>(c), time->time, charge);
}

int NodePoses::clipIndex(const std::vector<AnimationClip>& clips, const AnimationTime& time) {
  if (clips.empty()) throw InputError("/model/animation/clip", "the model has no animations");
  const auto unknown = [&](const std::string& what) {
    return InputError("/model/animation/clip", "the model has no animation " + what + " (its animations: " + clipList(clips) + ")");
  };
  if (const int* index = std::get_if<int>(&time.clip)) {
    if (*index < 0 || *index >= static_cast<int>(clips.size())) throw unknown(std::to_string(*index));
    return *index;
  }
  const std::string& wanted = std::get<std::string>(time.clip);
  for (size_t i = 0; i < clips.size(); ++i)
    if (clips[i].name == wanted) return static_cast<int>(i);
  const bool digits =
      !wanted.empty() && wanted.size() < 10 && std::all_of(wanted.begin(), wanted.end(), [](unsigned char c) { return std::isdigit(c); });
  if (digits && std::stoi(wanted) < static_cast<int>(clips.size())) return std::stoi(wanted);
  throw unknown("named '" + wanted + "'");
}

// Channel `c` of animation `index` at `time`: its sampler's keyframes read (every count
// checked against the others and charged before it is read) and evaluated into its node.
void NodePoses::apply(const tinygltf::Animation& animation, int index, int c, double time, const ChargeBytes& charge) {
  const tinygltf::AnimationChannel& channel = animation.channels[c];
  const std::string at = "/animations/" + std::to_string(index) + "/channels/" + std::to_string(c);
  const int node = channel.target_node;
  const std::string& path = channel.target_path;
  if (node < 0) return;  // a target this reader does not know (KHR_animation_pointer): the rest pose
  if (node >= static_cast<int>(g_.nodes.size())) throw InputError(where(at + "/target/node"), "node index out of range");
  const bool rotation = path == "rotation", weights = path == "weights";
  if (!rotation && !weights && path != "translation" && path != "scale")
    throw InputError(where(at + "/target/path"), "must be translation, rotation, scale or weights, got '" + path + "'");
  const tinygltf::Node& target = g_.nodes[node];
  if (weights && (target.mesh < 0 || target.mesh >= static_cast<int>(g_.meshes.size())))
    throw InputError(where(at + "/target/node"), "animates morph weights of a node without a mesh");
  if (channel.sampler < 0 || channel.sampler >= static_cast<int>(animation.samplers.size()))
    throw InputError(where(at + "/sampler"), "sampler index out of range");
  const tinygltf::AnimationSampler& s = animation.samplers[channel.sampler];
  const std::string samplerAt = "/animations/" + std::to_string(index) + "/samplers/" + std::to_string(channel.sampler);

  Keyframes k;
  k.interpolation = s.interpolation == "STEP"          ? Keyframes::Interpolation::Step
                    : s.interpolation == "CUBICSPLINE" ? Keyframes::Interpolation::CubicSpline
                                                       : Keyframes::Interpolation::Linear;
  k.width = weights ? targetCount(g_.meshes[target.mesh]) : rotation ? 4 : 3;
  if (k.width == 0) return;  // weights of a mesh without targets: nothing to move
  const tinygltf::Accessor& in = accessors_.accessor(s.input, samplerAt + "/input");
  const tinygltf::Accessor& out = accessors_.accessor(s.output, samplerAt + "/output");
  if (in.type != TINYGLTF_TYPE_SCALAR || in.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || in.count == 0)
    throw InputError(where(samplerAt + "/input"), "must be a non-empty accessor of float scalars (the keyframes' times)");
  const int expectedType = weights ? TINYGLTF_TYPE_SCALAR : rotation ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3;
  const uint64_t perKeyframe = (k.interpolation == Keyframes::Interpolation::CubicSpline ? 3 : 1) * (weights ? k.width : 1);
  if (out.type != expectedType || out.count / perKeyframe != in.count || out.count % perKeyframe != 0)
    throw InputError(where(samplerAt + "/output"), "must hold " + std::to_string(perKeyframe) + " " +
                                                       (weights    ? "SCALAR"
                                                        : rotation ? "VEC4"
                                                                   : "VEC3") +
                                                       " a keyframe for the input's " + std::to_string(in.count) + " keyframes");
  charge(checkedMul(in.count, sizeof(float)), samplerAt + "/input");
  charge(checkedMul(out.count, (weights ? 1 : k.width) * sizeof(float)), samplerAt + "/output");
  k.times = accessors_.readFloats(s.input, 1, samplerAt + "/input");
  for (size_t i = 0; i < k.times.size(); ++i)
    if (!std::isfinite(k.times[i]) || (i && k.times[i] < k.times[i - 1]))
      throw InputError(where(samplerAt + "/input"), "keyframe " + std::to_string(i) + "'s time is not finite or comes before the last");
  k.values = accessors_.readFloats(s.output, weights ? 1 : static_cast<int>(k.width), samplerAt + "/output");
  for (float v : k.values)
    if (!std::isfinite(v)) throw InputError(where(samplerAt + "/output"), "holds a value that is not finite");

  const std::vector<double> v = k.evaluate(time, rotation);
  if (weights) {
    morphed_[node] = v;
    return;
  }
  NodeTransform& t = animated_[node] ? *animated_[node] : animated_[node].emplace(restTransform(target));
  if (rotation) {
    const glm::dquat q(v[3], v[0], v[1], v[2]);
    if (glm::length(q) > 0) t.rotation = glm::normalize(q);
  } else {
    (path == "translation" ? t.translation : t.scale) = glm::dvec3(v[0], v[1], v[2]);
  }
}

glm::dmat4 NodePoses::local(int n) const {
  const tinygltf::Node& node = g_.nodes[n];
  if (animated_[n]) return animated_[n]->matrix();
  if (node.matrix.size() == 16) return glm::make_mat4(node.matrix.data());
  return restTransform(node).matrix();
}

std::vector<double> NodePoses::weights(int n, const tinygltf::Mesh& mesh) const {
  const bool own = !g_.nodes[n].weights.empty();
  std::vector<double> w = morphed_[n] ? *morphed_[n] : own ? g_.nodes[n].weights : mesh.weights;
  for (double v : w)
    if (!std::isfinite(v))
      throw InputError(where(own ? "/nodes/" + std::to_string(n) + "/weights" : "/meshes/" + std::to_string(g_.nodes[n].mesh) + "/weights"),
                       "holds a weight that is not finite");
  w.resize(targetCount(mesh), 0.0);
  return w;
}

}  // namespace lucent
