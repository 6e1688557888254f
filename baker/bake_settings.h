#pragma once
// The settings of one thickness bake: the `bake` object of scene.md, plus the choice of
// direction sampler (low-discrepancy in every product path; independent random only so
// that the benchmark can show what the low-discrepancy sequence buys).
#include <cstdint>
#include <optional>
#include <string>

namespace lucent::bake {

enum class Mode { Auto, Texture, Vertex };
enum class Falloff { None, Linear };
enum class Sampling { LowDiscrepancy, Independent };

struct Settings {
  Mode mode = Mode::Auto;
  int resolution = 512;               // texture side, 16..8192
  int samples = 64;                   // rays a point, 1..65536
  std::optional<double> maxDistance;  // model units; unset: half the bounding-sphere radius
  Falloff falloff = Falloff::None;
  uint32_t seed = 0;
  int dilate = 4;  // texels
  Sampling sampling = Sampling::LowDiscrepancy;
  // Refuse a bake that would cast more primary rays than this (0: no limit), so that a
  // request for 8192^2 texels x 65536 rays is an error, not hours of work. Not part of what
  // is baked: it does not change the result or the cache key.
  uint64_t maxRays = 0;
};

inline const char* modeName(Mode m) { return m == Mode::Texture ? "texture" : m == Mode::Vertex ? "vertex" : "auto"; }

}  // namespace lucent::bake
