#pragma once
// The command line's flags over the scenes it renders (lucent render --width, --environment, ...).
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/file_resolver.h"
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

}  // namespace lucent
