#include "pipeline/model_files.h"

#include <algorithm>
#include <filesystem>
#include <utility>

#include "core/file_resolver.h"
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

}  // namespace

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

}  // namespace lucent
