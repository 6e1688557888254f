#pragma once
// What POST /v1/models answers about a model it stored (interfaces.md "POST /v1/models"): what a
// client needs to write a scene for it (its size, variants, animations and materials) without
// reading the glTF itself.
#include <string>

#include <nlohmann/json.hpp>

#include "model/model.h"

namespace lucent {

// {"id", "name", "triangles", "variants", "animations", "materials", "bounds": {"center", "radius"}}.
nlohmann::json modelSummary(const std::string& id, const std::string& name, const Model& model);

// A material as the summary lists it: {"index", "name", "textures", "translucency", "extensions",
// "alphaMode"}; "textures" the slots a scene may replace or remove that hold one (scene.md
// "materials"), "extensions" the glTF material extensions that change how it is drawn.
nlohmann::json materialSummary(const Material& material, int index);

}  // namespace lucent
