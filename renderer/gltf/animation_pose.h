#pragma once
// The pose a model is drawn in (glTF 2.0 section 3.11, "Animations"): every node's local
// transform and morph weights, either as the file states them (the rest pose) or as one of its
// animations sets them at a time.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <tiny_gltf.h>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "gltf/accessor_reader.h"
#include "model/model.h"

namespace lucent {

// glTF's node transform T x R x S (section 3.5.3), the rotation a unit quaternion.
struct NodeTransform {
  glm::dvec3 translation{0};
  glm::dquat rotation{1, 0, 0, 0};
  glm::dvec3 scale{1};
  glm::dmat4 matrix() const;
};

// What reading an accessor will allocate (nullopt: more than 64 bits count), charged to the
// loader's budget before it is read.
using ChargeBytes = std::function<void(std::optional<uint64_t> bytes, const std::string& at)>;

// The model's animations as Model::animations lists them: name and keyframe range (the
// inputs' min and max, which glTF requires an animation's inputs to state).
std::vector<AnimationClip> animationClips(const tinygltf::Model& gltf);

class NodePoses {
 public:
  // The rest pose without `time`; else `time`'s clip (by name, else by an index written in
  // digits) evaluated at its time, clamped to each sampler's keyframes. InputError naming the
  // field for an unknown clip, a time that is not finite, and a sampler that cannot be evaluated.
  // `clips` are the model's (animationClips).
  NodePoses(const tinygltf::Model& gltf, const AccessorReader& accessors, const std::vector<AnimationClip>& clips,
            const std::optional<AnimationTime>& time, const ChargeBytes& charge, const std::string& name);

  // Node `n`'s transform relative to its parent.
  glm::dmat4 local(int n) const;
  // The morph weights node `n` draws mesh `mesh` with (section 3.7.2.2): the animation's, else
  // the node's, else the mesh's; one a target of the mesh, 0 where none is given. InputError
  // for a weight that is not finite (0 x infinity would make every vertex NaN).
  std::vector<double> weights(int n, const tinygltf::Mesh& mesh) const;

 private:
  void apply(const tinygltf::Animation& animation, int index, int channel, double time, const ChargeBytes& charge);
  static int clipIndex(const std::vector<AnimationClip>& clips, const AnimationTime& time);
  std::string where(const std::string& pointer) const { return name_ + ": " + pointer; }

  const tinygltf::Model& g_;
  const AccessorReader& accessors_;
  std::string name_;
  std::vector<std::optional<NodeTransform>> animated_;       // by node: a channel moved it
  std::vector<std::optional<std::vector<double>>> morphed_;  // by node: a weights channel set them
};

}  // namespace lucent
