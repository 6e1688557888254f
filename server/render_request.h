#pragma once
// What `lucent render` and `lucent validate` are asked to render, read from disk: a model file
// (a thumbnail with every default), a scene file, or one scene of a batch manifest.
#include <filesystem>
#include <future>
#include <list>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

#include "core/error.h"
#include "core/file_resolver.h"
#include "model/model.h"
#include "scene/scene_description.h"

namespace lucent {

// The output size given on the command line, which wins over the scene's.
struct SizeOverride {
  std::optional<int> width, height;
};

// A scene, its model and where the scene's own files are.
struct LoadedRequest {
  SceneDescription scene;
  std::shared_ptr<const Model> model;
  std::unique_ptr<FileResolver> sceneFiles;
};

// The model files a command has read, each read once while it is among the most recent few: a
// sweep renders one model many times, and the renderer keeps the GPU copy of a model it has
// drawn as long as the same Model is handed to it again. Safe to use from several threads (a
// batch loads ahead on two); a file asked for while it is loading waits for that load. A file
// changed on disk (size or modification time) is read again.
class ModelFiles {
 public:
  // The model and its loader's warnings; its failure, every time it is asked for.
  std::shared_ptr<const Model> load(const std::string& path, Warnings& warnings);

 private:
  static constexpr size_t kKept = 8;
  struct Loaded {
    std::shared_ptr<const Model> model;
    Warnings warnings;
  };
  struct Entry {
    std::string key;  // the canonical path, size and modification time
    std::shared_future<Loaded> loaded;
  };
  std::mutex mutex_;
  std::list<Entry> entries_;  // most recent first
};

bool isModelFile(const std::string& path);

// A model file as a thumbnail, or a scene file. Problems of a scene file name the file.
LoadedRequest loadRequest(const std::string& input, const SizeOverride& size, ModelFiles& models, Warnings& warnings);

// A scene given as JSON text, its model and files relative to `baseDir` (a manifest's line);
// its problems are prefixed with `where` ("sweep.jsonl:12").
LoadedRequest loadSceneText(std::string_view text, const std::string& where, const std::filesystem::path& baseDir, const SizeOverride& size,
                            ModelFiles& models, Warnings& warnings);

}  // namespace lucent
