#pragma once
// The thickness bake of one material (baking.md): choose texture or vertex mode, place
// the surface points, estimate t at each against the whole model, and in texture mode
// dilate the islands. A pure function of the mesh, the material and the settings.
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bake_mesh.h"
#include "core/bake_settings.h"
#include "occluder_scene.h"

namespace lucent::bake {

// Input the bake cannot use (no triangles, settings out of range, texture mode without
// UVs); `field` names the setting or part at fault.
class BakeError : public std::runtime_error {
 public:
  BakeError(std::string field, const std::string& message, bool overBudget = false)
      : std::runtime_error(message), field(std::move(field)), overBudget(overBudget) {}
  std::string field;
  bool overBudget;  // the input is fine, but the bake would cast more rays than allowed
};

struct BakeResult {
  Mode mode = Mode::Texture;        // what was baked: never Auto
  std::string reason;               // why auto chose the mode, or what the chosen mode lost
  int resolution = 0;               // texture mode
  int channels = 1;                 // channelsOf(law): the values are channel after channel, each a whole map or vertex array
  std::vector<float> map;           // texture mode: resolution^2 values of t a channel, row 0 at v = 0; uncovered texels 0
  std::vector<float> vertexValues;  // vertex mode: t per Mesh vertex a channel (0 for vertices of other materials)
  double overlapFraction = 0;
  double maxDistance = 0;  // the one used (model units)
  uint64_t rays = 0;
  double seconds = 0;
};

// Rejects settings out of the ranges of baking.md.
void checkSettings(const Settings& settings);

// Above this fraction of overlapping texels, auto falls back to vertex mode.
inline constexpr double kMaxOverlapFraction = 0.01;

// `progress` is called from worker threads with a fraction in [0, 1], after every batch of
// about 4096 rays; an exception it throws stops the bake and reaches the caller.
BakeResult bakeMaterial(const Mesh& mesh, const OccluderScene& occluders, int material, const Settings& settings,
                        const std::function<void(double)>& progress = {});

// Whether `material` draws any triangle of `mesh`.
bool materialHasTriangles(const Mesh& mesh, int material);

}  // namespace lucent::bake
