#pragma once
// The tables that do not depend on the request, computed when lucent is built (by
// make_builtin_tables.cpp, with the same code a request's environment runs) and compiled in,
// so that a process pays nothing to light with the default environment: the split-sum BRDF
// table with the sheen's albedo at 4096 samples a texel, and the built-in studio's SH and prefiltered levels.
#include <cstddef>

namespace lucent::builtin {

inline constexpr int kBrdfLutSize = 32;
inline constexpr int kBrdfLutSamples = 4096;
extern const float kBrdfLut[kBrdfLutSize * kBrdfLutSize * 3];  // (A, B, E_s), rows by roughness

extern const float kStudioIrradianceSh[9 * 3];
extern const float kStudioSpecular[];  // PrefilterSettings{}'s levels, RGB, one after the other
extern const size_t kStudioSpecularFloats;

}  // namespace lucent::builtin
