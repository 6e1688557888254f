#pragma once
// What `lucent render` and `lucent validate` are asked to render, read from disk: a model file
// (a thumbnail with every default), a scene file, or one scene of a batch manifest.
#include <filesystem>
#include <functional>
#include <future>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/file_resolver.h"
#include "model/model.h"
#include "scene/scene_description.h"

namespace lucent {

// What the command line sets over every scene it renders (--width, --background, --azimuth,
// ...): each flag is its scene key (scene.md), merged into the scene's JSON (RFC 7386) before
// the scene is validated, so that the schema checks a flag's value exactly as it checks the
// key's, and a problem with it names the flag.
class SceneOverrides {
 public:
  // Merges `value` in at `keyPointer` (RFC 7386).
  void set(const std::string& flag, const std::string& keyPointer, nlohmann::json value);
  // Sets `keyPointer` to `value` whole, after the merge: what a merge patch cannot say (null,
  // or an object that must not keep the scene's other members). Problems below the key are
  // the flag's.
  void replace(const std::string& flag, const std::string& keyPointer, nlohmann::json value);
  // --environment: "studio", "none", or a .hdr/.exr file (relative to the working directory),
  // replacing the scene's environment.
  void setEnvironment(const std::string& flag, const std::string& value);

  // The scene with the flags merged in, parsed; its problems at `where` ("scene.json"), those
  // of a flag's key named by the flag. The camera flags turn a framing camera only: a scene
  // whose camera is explicit or the glTF's is refused, naming the flag.
  SceneDescription parse(nlohmann::json scene, const std::string& where) const;

  // The files a scene may read: its own (`sceneFiles`), and the one --environment names.
  std::unique_ptr<FileResolver> files(std::unique_ptr<FileResolver> sceneFiles) const;

 private:
  struct Flag {
    std::string key;   // the JSON pointer it sets
    std::string flag;  // as the command line spells it
    bool whole;        // replaced: the pointers below the key are the flag's too
  };
  nlohmann::json patch_ = nlohmann::json::object();
  std::vector<std::pair<nlohmann::json::json_pointer, nlohmann::json>> replaced_;
  std::string environmentFile_;  // absolute; its own URI in the scene
  std::vector<Flag> flags_;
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

bool isModelFile(const std::string& path);

// Settles a request's output (its format, against the file it goes to) once the scene is known
// and before its model is read: a name that cannot work fails without reading a model.
using OutputSettler = std::function<void(OutputDescription&)>;

// A model file as a thumbnail, or a scene file. Problems of a scene file name the file.
LoadedRequest loadRequest(const std::string& input, const SceneOverrides& overrides, ModelFiles& models, Warnings& warnings,
                          const OutputSettler& settle = {});

// A scene the user wrote (a manifest's line, already parsed with the overrides), with its model,
// which may sit anywhere relative to `sceneDir` (the user's own files, as a scene file's is).
LoadedRequest loadScene(SceneDescription scene, const std::filesystem::path& sceneDir, const SceneOverrides& overrides, ModelFiles& models,
                        Warnings& warnings, const OutputSettler& settle = {});

}  // namespace lucent
