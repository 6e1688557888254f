#include "pipeline/sweep_manifest.h"

#include <filesystem>
#include <fstream>
#include <set>
#include <vector>

#include "core/bounded_json.h"
#include "core/error.h"
#include "core/file_resolver.h"
#include "core/number_text.h"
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

namespace {

uint64_t shardNumber(const std::string& text, const std::string& where) { return parseInteger(where, text, 0, 1'000'000); }

}  // namespace

Shard shardOf(const std::string& flag, const Environment& environment) {
  Shard s;
  if (!flag.empty()) {
    const size_t slash = flag.find('/');
    if (slash == std::string::npos) throw InputError("--shard", "expects I/N (0 <= I < N), got '" + flag + "'");
    s = {shardNumber(flag.substr(0, slash), "--shard"), shardNumber(flag.substr(slash + 1), "--shard")};
  } else if (const char* id = environment("SLURM_ARRAY_TASK_ID"), *count = environment("SLURM_ARRAY_TASK_COUNT"); id && count) {
    const char* min = environment("SLURM_ARRAY_TASK_MIN");
    const uint64_t first = min ? shardNumber(min, "SLURM_ARRAY_TASK_MIN") : 0, task = shardNumber(id, "SLURM_ARRAY_TASK_ID");
    if (task < first) throw InputError("SLURM_ARRAY_TASK_ID", "is below SLURM_ARRAY_TASK_MIN");
    s = {task - first, shardNumber(count, "SLURM_ARRAY_TASK_COUNT")};
  }
  if (s.count == 0 || s.index >= s.count)
    throw InputError(flag.empty() ? "SLURM_ARRAY_TASK_ID" : "--shard",
                     "shard " + s.name() + " is not one of N shards 0..N-1 (an array of ids with a step needs --shard)");
  return s;
}

void readManifest(const std::string& path, const Shard& shard,
                  const std::function<std::string(const std::string& line, const std::string& label, bool mine)>& add) {
  std::ifstream text(path);
  if (!text) readFile(path);  // its error: missing, unreadable or not a file
  std::vector<Problem> problems;
  std::set<std::string> outputs;
  std::string line;
  uint64_t index = 0;
  for (int number = 1; std::getline(text, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const bool mine = index++ % shard.count == shard.index;
    const std::string label = path + ":" + std::to_string(number);
    try {
      if (line.size() > kMaxManifestLine)
        throw InputError(
            label, "the line is " + std::to_string(line.size()) + " bytes; at most " + std::to_string(kMaxManifestLine) + " are allowed",
            InputErrorKind::TooLarge);
      const std::string output = add(line, label, mine);
      if (!outputs.insert(output).second) throw InputError(label + ": /output", "writes " + output + ", as an earlier line does");
    } catch (const InputError& e) {
      problems.insert(problems.end(), e.problems().begin(), e.problems().end());
    }
  }
  if (!problems.empty()) throw InputError(problems);
  if (index == 0) throw InputError(path, "has no lines to render");
}

ImageFormat formatOfOutputName(const std::string& path, const std::string& where) {
  if (const std::optional<ImageFormat> f = formatFromExtension(path)) return *f;
  throw InputError(where.empty() ? path : where, "'" + path + "' is not named as an image: end it in .png, .jpg, .jpeg, .webp or .exr");
}

}  // namespace lucent
