#include "pipeline/render_request.h"

#include <algorithm>

#include "core/bounded_json.h"
#include "core/recently_used.h"
#include "gltf/gltf_loader.h"

namespace lucent {
namespace {

namespace fs = std::filesystem;

std::shared_ptr<const Model> loadModelFile(const std::string& path, const std::optional<AnimationTime>& pose, Warnings& warnings) {
  // The glTF's own files must stay in its directory: a model is not trusted to name paths.
  DirectoryResolver modelFiles(fs::path(path).parent_path().string());
  return loadModel(readFile(path), path, modelFiles, warnings, {}, Cancellation::none(), pose);
}

// Who a file is now; empty when it cannot be asked (readFile will say why).
std::string fileIdentity(const std::string& path) {
  std::error_code ec;
  const fs::path canonical = fs::canonical(path, ec);
  if (ec) return {};
  const auto size = fs::file_size(canonical, ec);
  const auto modified = fs::last_write_time(canonical, ec);
  if (ec) return {};
  return canonical.string() + "\n" + std::to_string(size) + "\n" + std::to_string(modified.time_since_epoch().count());
}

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

LoadedRequest loadScene(SceneDescription scene, const fs::path& sceneDir, const SceneOverrides& overrides, ModelFiles& models,
                        Warnings& warnings, const OutputSettler& settle) {
  if (settle) settle(scene.output);
  checkOutput(scene.output);  // with the format settled
  const OutputDescription& o = scene.output;
  if (o.resolvedFormat() == ImageFormat::Jpeg && o.backgroundWritten.value && o.background.a < 1)
    warnings.add(
        "/output/background: a JPEG holds no alpha: the image is composited over white, not over the transparent background "
        "asked for (png, webp and exr keep it)");
  if (scene.modelId)
    throw InputError("/model/id", "names a model uploaded to `lucent serve` (POST /v1/models); the command line reads model.uri");
  LoadedRequest req;
  const fs::path modelPath = sceneDir / scene.modelUri;
  if (!fs::exists(modelPath) && !fs::is_symlink(modelPath))
    throw InputError(modelPath.string(), "no such file (looked for in " +
                                             fs::absolute(modelPath).parent_path().lexically_normal().string() +
                                             ": a scene names its model from its own folder, a manifest's line from the manifest's)");
  req.model = models.load(modelPath.string(), scene.animation, warnings);
  req.scene = std::move(scene);
  req.sceneFiles = overrides.files(std::make_unique<DirectoryResolver>(sceneDir.string()));
  return req;
}

std::shared_ptr<const Model> ModelFiles::load(const std::string& path, const std::optional<AnimationTime>& pose, Warnings& warnings) {
  const std::string file = fileIdentity(path);
  if (file.empty()) return loadModelFile(path, pose, warnings);
  const std::string key = file + poseKey(pose);
  std::shared_future<Loaded> loaded;
  std::promise<Loaded> loading;
  bool loadHere = false;
  {
    const std::lock_guard lock(mutex_);
    if (const Entry* e = findAndRaise(entries_, [&](const Entry& e) { return e.key == key; })) {
      loaded = e->loaded;
    } else {
      loaded = loading.get_future().share();
      loadHere = true;
      entries_.push_front({key, loaded});
      if (entries_.size() > kKept) entries_.pop_back();
    }
  }
  if (loadHere) {  // outside the lock: others asking for this file meanwhile wait on `loaded`
    try {
      Loaded l;
      l.model = loadModelFile(path, pose, l.warnings);
      loading.set_value(std::move(l));
    } catch (...) {
      loading.set_exception(std::current_exception());
    }
  }
  const Loaded& l = loaded.get();
  const std::lock_guard lock(mutex_);
  const auto entry = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.key == key; });
  if (entry == entries_.end() || !std::exchange(entry->warned, true))
    warnings.lines.insert(warnings.lines.end(), l.warnings.lines.begin(), l.warnings.lines.end());
  return l.model;
}

bool isModelFile(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  return ext == ".glb" || ext == ".gltf" || ext == ".GLB" || ext == ".GLTF";
}

LoadedRequest loadRequest(const std::string& input, const SceneOverrides& overrides, ModelFiles& models, Warnings& warnings,
                          const OutputSettler& settle) {
  const fs::path dir = fs::path(input).parent_path();
  if (isModelFile(input))  // a thumbnail: a scene of the model beside it, every default and what the command line sets
    return loadScene(overrides.parse({{"model", {{"uri", fs::path(input).filename().string()}}}}, input), dir, overrides, models, warnings,
                     settle);
  const std::vector<uint8_t> text = readFile(input);
  const std::string_view json(reinterpret_cast<const char*>(text.data()), text.size());
  return loadScene(overrides.parse(parseBoundedJson(json, kMaxSceneDepth, input), input), dir, overrides, models, warnings, settle);
}

}  // namespace lucent
