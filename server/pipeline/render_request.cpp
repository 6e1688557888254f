#include "pipeline/render_request.h"

#include "core/bounded_json.h"

namespace lucent {

namespace fs = std::filesystem;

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
