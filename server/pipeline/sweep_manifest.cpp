#include "pipeline/sweep_manifest.h"

#include <filesystem>

#include "core/bounded_json.h"
#include "core/error.h"
#include "core/file_resolver.h"
#include "scene/scene_description.h"

namespace lucent {
namespace {

// A relative path below --out-dir, without "..", and an image's name. Links already inside
// --out-dir are followed: the directory is the user's own.
std::string manifestOutput(const std::string& output, const std::string& where) {
  try {
    checkRelativeUri(output, where);
  } catch (const InputError&) {
    throw InputError(where, "'" + output + "' must be a relative path inside --out-dir, without '..'");
  }
  formatOfOutputName(output, where);
  return std::filesystem::path(output).lexically_normal().string();
}

}  // namespace

ManifestLine readManifestLine(const std::string& line, const std::string& label) {
  nlohmann::json entry = parseBoundedJson(line, kMaxSceneDepth + 1, label);
  if (!entry.is_object() || !entry.contains("output") || !entry["output"].is_string() || !entry.contains("scene") ||
      !entry["scene"].is_object())
    throw InputError(label, "a line is {\"output\": \"NAME.png\", \"scene\": {...}}");
  return {manifestOutput(entry["output"].get<std::string>(), label + ": /output"), std::move(entry["scene"])};
}

ImageFormat formatOfOutputName(const std::string& path, const std::string& where) {
  if (const std::optional<ImageFormat> f = formatFromExtension(path)) return *f;
  throw InputError(where.empty() ? path : where, "'" + path + "' is not named as an image: end it in .png, .jpg, .jpeg, .webp or .exr");
}

}  // namespace lucent
