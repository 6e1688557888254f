#pragma once
// What `lucent render` and `lucent validate` are asked to render, read from disk: a model file
// (a thumbnail with every default), a scene file, or one scene of a batch manifest.
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "core/error.h"
#include "core/file_resolver.h"
#include "model/model.h"
#include "pipeline/model_files.h"
#include "pipeline/scene_overrides.h"
#include "scene/scene_description.h"

namespace lucent {

// A scene, its model and where the scene's own files are.
struct LoadedRequest {
  SceneDescription scene;
  std::shared_ptr<const Model> model;
  std::unique_ptr<FileResolver> sceneFiles;
};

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
