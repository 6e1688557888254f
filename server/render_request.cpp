#include "render_request.h"

#include "gltf/gltf_loader.h"

namespace lucent {
namespace {

namespace fs = std::filesystem;

SceneDescription parseSceneAt(std::string_view text, const std::string& where) {
  try {
    return parseScene(std::string(text));
  } catch (InputError& e) {
    std::vector<Problem> problems = e.problems();
    for (Problem& p : problems) p.pointer = where + ": " + (p.pointer.empty() ? "/" : p.pointer);
    throw InputError(problems, e.kind());
  }
}

std::shared_ptr<const Model> loadModelFile(const std::string& path, Warnings& warnings) {
  // The glTF's own files must stay in its directory: a model is not trusted to name paths.
  DirectoryResolver modelFiles(fs::path(path).parent_path().string());
  return loadModel(readFile(path), path, modelFiles, warnings);
}

// A scene the user wrote: its model may sit anywhere relative to `sceneDir`.
LoadedRequest loadScene(SceneDescription scene, const fs::path& sceneDir, const SizeOverride& size, Warnings& warnings) {
  if (size.width) scene.output.width = *size.width;
  if (size.height) scene.output.height = *size.height;
  checkOutput(scene.output);  // the size rules again, after the overrides
  LoadedRequest req;
  req.model = loadModelFile((sceneDir / scene.modelUri).string(), warnings);
  req.scene = std::move(scene);
  req.sceneFiles = std::make_unique<DirectoryResolver>(sceneDir.string());
  return req;
}

}  // namespace

bool isModelFile(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  return ext == ".glb" || ext == ".gltf" || ext == ".GLB" || ext == ".GLTF";
}

LoadedRequest loadRequest(const std::string& input, const SizeOverride& size, Warnings& warnings) {
  if (!isModelFile(input)) {
    const std::vector<uint8_t> text = readFile(input);
    return loadScene(parseSceneAt(std::string_view(reinterpret_cast<const char*>(text.data()), text.size()), input),
                     fs::path(input).parent_path(), size, warnings);
  }
  LoadedRequest req;
  req.scene = thumbnailScene(fs::path(input).filename().string(), size.width.value_or(512), size.height.value_or(512));
  req.model = loadModelFile(input, warnings);
  req.sceneFiles = std::make_unique<DirectoryResolver>(fs::path(input).parent_path().string());
  return req;
}

LoadedRequest loadSceneText(std::string_view text, const std::string& where, const fs::path& baseDir, const SizeOverride& size,
                            Warnings& warnings) {
  return loadScene(parseSceneAt(text, where), baseDir, size, warnings);
}

}  // namespace lucent
