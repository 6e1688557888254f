#pragma once
// The settings of one thickness bake: the `bake` object of scene.md, plus the choice of
// direction sampler (low-discrepancy in every product path; independent random only so
// that the benchmark can show what the low-discrepancy sequence buys).
#include <cstdint>
#include <optional>
#include <string>

#include <glm/glm.hpp>

namespace lucent::bake {

enum class Mode { Auto, Texture, Vertex };
enum class Falloff { None, Linear };
// What t says (baking.md): the talk's occlusion, one channel; or the transmittance of a
// medium of a mean free path per channel, three.
enum class Law { Occlusion, Transmittance };
enum class Sampling { LowDiscrepancy, Independent };

// What each integer setting may be. The `bake` object of schemas/scene.schema.json states the
// same ranges (tests/server/bake_ranges_test.cpp holds the two equal); the command line's
// `lucent bake` options and the service's query parameters are checked against these.
struct SettingRange {
  int min, max;
  bool contains(int v) const { return v >= min && v <= max; }
};
inline constexpr SettingRange kResolutionRange{16, 8192};  // texels a side
inline constexpr SettingRange kSamplesRange{1, 65536};     // rays a point
inline constexpr SettingRange kDilateRange{0, 64};         // texels
// The longest ray a scene, a query or a flag may ask for (in the units scene.md gives each):
// above 0 and at most this, the schema's maximum (tests/server/bake_ranges_test.cpp).
inline constexpr double kMaxDistanceLimit = 1e15;

struct Settings {
  Mode mode = Mode::Auto;
  int resolution = 512;               // texture side, kResolutionRange
  int samples = 64;                   // rays a point, kSamplesRange
  std::optional<double> maxDistance;  // model units; unset: half the bounding-sphere radius
  Falloff falloff = Falloff::None;
  Law law = Law::Occlusion;
  glm::dvec3 meanFreePath{0.001};  // model units, R G B: the transmittance law's
  uint32_t seed = 0;
  int dilate = 4;  // texels, kDilateRange
  Sampling sampling = Sampling::LowDiscrepancy;
  // Refuse a bake that would cast more primary rays than this (0: no limit), so that a
  // request for 8192^2 texels x 65536 rays is an error, not hours of work. Not part of what
  // is baked: it does not change the result or the cache key.
  uint64_t maxRays = 0;
};

// Values a point: 1 (occlusion) or 3 (transmittance, R G B).
inline int channelsOf(Law law) { return law == Law::Transmittance ? 3 : 1; }

inline const char* modeName(Mode m) { return m == Mode::Texture ? "texture" : m == Mode::Vertex ? "vertex" : "auto"; }

}  // namespace lucent::bake
