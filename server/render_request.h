#pragma once
// What `lucent render` and `lucent validate` are asked to render, read from disk: a model file
// (a thumbnail with every default), a scene file, or one scene of a batch manifest.
#include <filesystem>
#include <memory>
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

bool isModelFile(const std::string& path);

// A model file as a thumbnail, or a scene file. Problems of a scene file name the file.
LoadedRequest loadRequest(const std::string& input, const SizeOverride& size, Warnings& warnings);

// A scene given as JSON text, its model and files relative to `baseDir` (a manifest's line);
// its problems are prefixed with `where` ("sweep.jsonl:12").
LoadedRequest loadSceneText(std::string_view text, const std::string& where, const std::filesystem::path& baseDir, const SizeOverride& size,
                            Warnings& warnings);

}  // namespace lucent
