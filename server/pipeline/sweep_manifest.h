#pragma once
// A sweep manifest's line as a stranger wrote it (interfaces.md, `lucent render --manifest`):
// {"output": "NAME.png", "scene": {...}}, its JSON bounded in depth, its output a relative path
// below --out-dir that names an image. The scene is the scene parser's (scene_description.h).
#include <string>

#include <nlohmann/json.hpp>

#include "image/image_output.h"

namespace lucent {

struct ManifestLine {
  std::string output;    // normalised, relative to --out-dir
  nlohmann::json scene;  // an object; not yet parsed as a scene
};

// InputError naming `label` ("SWEEP.jsonl:LINE") and the field at fault.
ManifestLine readManifestLine(const std::string& line, const std::string& label);

// The format a named output's extension gives; InputError at `where` (else the path) when it
// gives none.
ImageFormat formatOfOutputName(const std::string& path, const std::string& where = "");

}  // namespace lucent
