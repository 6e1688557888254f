#pragma once
// A sweep manifest (interfaces.md, `lucent render --manifest`): a file of lines, each
// {"output": "NAME.png", "scene": {...}} as a stranger wrote it, its JSON bounded in depth, its
// output a relative path below --out-dir that names an image (the scene is the scene parser's,
// scene_description.h); and the share of its lines one task of a sharded sweep renders.
#include <cstdint>
#include <functional>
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

// A task's share of a manifest: the lines i with i % count == index, counting non-blank lines.
struct Shard {
  uint64_t index = 0, count = 1;
  std::string name() const { return std::to_string(index) + "/" + std::to_string(count); }
  bool operator==(const Shard&) const = default;
};

// The environment as shardOf reads it: a variable's value, or null where it is not set.
using Environment = std::function<const char*(const char*)>;

// The task's share: `--shard I/N` (`flag`, when not empty), else the job array's task as Slurm
// names it (SLURM_ARRAY_TASK_ID and _COUNT, counted from SLURM_ARRAY_TASK_MIN: an array of
// consecutive ids, as `sbatch --array=0-7` or `--array=1-8` makes), else the whole manifest.
// InputError naming the flag or the variable for a share that is not one of N.
Shard shardOf(const std::string& flag, const Environment& environment);

// The longest line a manifest may have: a scene with its data: URIs belongs in a file of its own.
inline constexpr size_t kMaxManifestLine = 16 << 20;

// Reads the manifest at `path`: `add` gets every non-blank line with its label ("PATH:LINE") and
// whether it is `shard`'s, and returns the file the line writes, or throws InputError for a line
// that is not a job. Every line is checked, whichever shard it falls to, so that all the tasks of
// a sharded sweep agree. The lines that are not jobs (also one over kMaxManifestLine bytes, or one
// that writes what an earlier line writes) are refused together, in one InputError, before any
// is rendered: a sweep with a typo is fixed, not half run. So is a manifest without lines.
void readManifest(const std::string& path, const Shard& shard,
                  const std::function<std::string(const std::string& line, const std::string& label, bool mine)>& add);

// The format a named output's extension gives; InputError at `where` (else the path) when it
// gives none.
ImageFormat formatOfOutputName(const std::string& path, const std::string& where = "");

}  // namespace lucent
