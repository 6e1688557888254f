#include "pipeline/scene_overrides.h"

#include <algorithm>
#include <filesystem>

namespace lucent {
namespace {

namespace fs = std::filesystem;

// The scene's own files, and one file the command line named, by its absolute path.
class WithNamedFile : public FileResolver {
 public:
  WithNamedFile(std::unique_ptr<FileResolver> scene, std::string path) : scene_(std::move(scene)), path_(std::move(path)) {}
  std::vector<uint8_t> read(const std::string& uri) const override { return uri == path_ ? readFile(path_) : scene_->read(uri); }

 private:
  std::unique_ptr<FileResolver> scene_;
  std::string path_;
};

}  // namespace

void SceneOverrides::setEnvironment(const std::string& flag, const std::string& value) {
  if (value == "none") {
    replace(flag, "/environment", nullptr);
  } else if (value == "studio") {
    replace(flag, "/environment", nlohmann::json::object());
  } else {
    environmentFile_ = fs::absolute(value).lexically_normal().string();
    replace(flag, "/environment", nlohmann::json::object({{"uri", environmentFile_}}));
  }
}

void SceneOverrides::replace(const std::string& flag, const std::string& keyPointer, nlohmann::json value) {
  replaced_.emplace_back(nlohmann::json::json_pointer(keyPointer), std::move(value));
  flags_.push_back({keyPointer, flag, true});
}

std::unique_ptr<FileResolver> SceneOverrides::files(std::unique_ptr<FileResolver> sceneFiles) const {
  if (environmentFile_.empty()) return sceneFiles;
  return std::make_unique<WithNamedFile>(std::move(sceneFiles), environmentFile_);
}

void SceneOverrides::set(const std::string& flag, const std::string& keyPointer, nlohmann::json value) {
  patch_[nlohmann::json::json_pointer(keyPointer)] = std::move(value);
  flags_.push_back({keyPointer, flag, false});
}

SceneDescription SceneOverrides::parse(nlohmann::json scene, const std::string& where) const {
  for (const Flag& f : flags_)
    if (f.key.rfind("/camera/frame/", 0) == 0 && scene.contains("camera") &&
        !(scene["camera"].is_object() && scene["camera"].contains("frame")))
      throw InputError(f.flag, "turns the framing camera, and " + where + "'s camera is not one (it names a position or a glTF camera)");
  scene.merge_patch(patch_);
  for (const auto& [key, value] : replaced_) scene[key] = value;
  try {
    return parseSceneJson(scene);
  } catch (InputError& e) {
    std::vector<Problem> problems = e.problems();
    for (Problem& p : problems) {
      const auto flag = std::find_if(flags_.begin(), flags_.end(), [&](const Flag& f) {
        return p.pointer == f.key || (f.whole && p.pointer.rfind(f.key + "/", 0) == 0);
      });
      p.pointer = flag != flags_.end() ? flag->flag : where + ": " + (p.pointer.empty() ? "/" : p.pointer);
    }
    throw InputError(problems, e.kind());
  }
}

}  // namespace lucent
