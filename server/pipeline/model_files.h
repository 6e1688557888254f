#pragma once
// The model files a command reads from disk, each read once while it is among the recent few.
#include <future>
#include <list>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "core/error.h"
#include "model/model.h"

namespace lucent {

// The model files a command has read, each read once while it is among the most recent few: a
// sweep renders one model many times, and the renderer keeps the GPU copy of a model it has
// drawn as long as the same Model is handed to it again. Safe to use from several threads (a
// batch loads ahead on two); a file asked for while it is loading waits for that load. The key
// is the file's canonical path, size and modification time: a .gltf whose .bin or textures
// change while its own file does not is not read again.
class ModelFiles {
 public:
  // The model, and its loader's warnings the first time it is asked for (a batch says a model's
  // warnings once, not once a line that renders it); its failure, every time. Each pose of a
  // file is a model of its own.
  std::shared_ptr<const Model> load(const std::string& path, const std::optional<AnimationTime>& pose, Warnings& warnings);

 private:
  static constexpr size_t kKept = 8;
  struct Loaded {
    std::shared_ptr<const Model> model;
    Warnings warnings;
  };
  struct Entry {
    std::string key;  // the canonical path, size and modification time, and the pose (poseKey)
    std::shared_future<Loaded> loaded;
    bool warned = false;  // its warnings were handed to a caller
  };
  std::mutex mutex_;
  std::list<Entry> entries_;  // most recent first
};

// Whether `path` names a model (.glb or .gltf, in either case) rather than a scene.
bool isModelFile(const std::string& path);

}  // namespace lucent
