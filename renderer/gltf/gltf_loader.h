#pragma once
// glTF 2.0 in: a .glb or .gltf read into a Model, every budget checked before it is spent.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/cancellation.h"
#include "core/error.h"
#include "core/file_resolver.h"
#include "image/texture_decode.h"
#include "model/model.h"

namespace lucent {

// Budgets a model is checked against before the memory they bound is allocated.
struct ModelLimits {
  uint64_t maxTriangles = 50'000'000;
  uint64_t maxDecodedBytes = 4ull << 30;  // accessor data read and vertices built, every primitive together
  uint64_t maxNodeInstances = 100'000;    // nodes placed by the default scene, counted once per path to them
  uint64_t maxJsonBytes = 256ull << 20;   // the glTF's JSON (a GLB's JSON chunk, a .gltf's text)
  int maxJsonDepth = 64;                  // nesting of that JSON (extras included)
  // What converting KHR_materials_pbrSpecularGlossiness's textures may decode and allocate,
  // the whole model together: the renderer's own texture budget (texture_decode.h).
  TextureLimits textures;
};

// Loads a .glb or .gltf from its bytes; `resolver` supplies its external buffers and images.
// Throws InputError naming the file and glTF object at fault.
// `cancel` is checked at every node and primitive. The model is built in the pose
// `animation` gives (animation_pose.h), else in its rest pose: its nodes' own transforms and
// morph weights, its skins at those.
std::shared_ptr<const Model> loadModel(const std::vector<uint8_t>& bytes, const std::string& name, const FileResolver& resolver,
                                       Warnings& warnings, const ModelLimits& limits = {},
                                       const Cancellation& cancel = Cancellation::none(),
                                       const std::optional<AnimationTime>& animation = std::nullopt);

}  // namespace lucent
