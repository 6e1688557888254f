#include "render_request.h"

#include "core/recently_used.h"
#include "gltf/gltf_loader.h"

namespace lucent {
namespace {

namespace fs = std::filesystem;

std::shared_ptr<const Model> loadModelFile(const std::string& path, Warnings& warnings) {
  // The glTF's own files must stay in its directory: a model is not trusted to name paths.
  DirectoryResolver modelFiles(fs::path(path).parent_path().string());
  return loadModel(readFile(path), path, modelFiles, warnings);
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

}  // namespace

SceneDescription parseSceneAt(std::string_view text, const std::string& where) {
  try {
    return parseScene(std::string(text));
  } catch (InputError& e) {
    std::vector<Problem> problems = e.problems();
    for (Problem& p : problems) p.pointer = where + ": " + (p.pointer.empty() ? "/" : p.pointer);
    throw InputError(problems, e.kind());
  }
}

LoadedRequest loadScene(SceneDescription scene, const fs::path& sceneDir, const SizeOverride& size, ModelFiles& models, Warnings& warnings,
                        const OutputSettler& settle) {
  if (size.width) scene.output.width = *size.width;
  if (size.height) scene.output.height = *size.height;
  if (settle) settle(scene.output);
  checkOutput(scene.output);  // the size rules again, after the overrides
  LoadedRequest req;
  req.model = models.load((sceneDir / scene.modelUri).string(), warnings);
  req.scene = std::move(scene);
  req.sceneFiles = std::make_unique<DirectoryResolver>(sceneDir.string());
  return req;
}

std::shared_ptr<const Model> ModelFiles::load(const std::string& path, Warnings& warnings) {
  const std::string key = fileIdentity(path);
  if (key.empty()) return loadModelFile(path, warnings);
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
      l.model = loadModelFile(path, l.warnings);
      loading.set_value(std::move(l));
    } catch (...) {
      loading.set_exception(std::current_exception());
    }
  }
  const Loaded& l = loaded.get();
  warnings.lines.insert(warnings.lines.end(), l.warnings.lines.begin(), l.warnings.lines.end());
  return l.model;
}

bool isModelFile(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  return ext == ".glb" || ext == ".gltf" || ext == ".GLB" || ext == ".GLTF";
}

LoadedRequest loadRequest(const std::string& input, const SizeOverride& size, ModelFiles& models, Warnings& warnings,
                          const OutputSettler& settle) {
  if (!isModelFile(input)) {
    const std::vector<uint8_t> text = readFile(input);
    return loadScene(parseSceneAt(std::string_view(reinterpret_cast<const char*>(text.data()), text.size()), input),
                     fs::path(input).parent_path(), size, models, warnings, settle);
  }
  LoadedRequest req;
  req.scene = thumbnailScene(fs::path(input).filename().string(), size.width.value_or(512), size.height.value_or(512));
  if (settle) settle(req.scene.output);
  req.model = models.load(input, warnings);
  req.sceneFiles = std::make_unique<DirectoryResolver>(fs::path(input).parent_path().string());
  return req;
}


}  // namespace lucent
