#pragma once
// The sRGB transfer function (IEC 61966-2-1), both ways, on values in [0, 1]: the one
// statement of it on the CPU (textures' mips, JPEG's composite over white, the
// specular-glossiness conversion). The shaders' is output.glsl's srgbEncode.
#include <cmath>

namespace lucent {

inline float srgbDecode(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }
inline float srgbEncode(float l) { return l <= 0.0031308f ? 12.92f * l : 1.055f * std::pow(l, 1.0f / 2.4f) - 0.055f; }

}  // namespace lucent
