// Display transforms of scene.md "output": the tone maps and the sRGB transfer function.

// Khronos PBR Neutral (KHR, 2024).
vec3 toneMapPbrNeutral(vec3 color) {
  const float startCompression = 0.8 - 0.04;
  const float desaturation = 0.15;
  float x = min(color.r, min(color.g, color.b));
  float offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
  color -= offset;
  float peak = max(color.r, max(color.g, color.b));
  if (peak < startCompression) return color;
  const float d = 1.0 - startCompression;
  float newPeak = 1.0 - d * d / (peak + d - startCompression);
  color *= newPeak / peak;
  float g = 1.0 - 1.0 / (desaturation * (peak - newPeak) + 1.0);
  return mix(color, vec3(newPeak), g);
}

// Stephen Hill's fit of the ACES RRT + sRGB ODT.
vec3 toneMapAces(vec3 color) {
  const mat3 inputMatrix = mat3(0.59719, 0.07600, 0.02840, 0.35458, 0.90834, 0.13383, 0.04823, 0.01566, 0.83777);
  const mat3 outputMatrix = mat3(1.60475, -0.10208, -0.00327, -0.53108, 1.10813, -0.07276, -0.07367, -0.00605, 1.07602);
  vec3 v = inputMatrix * color;
  v = (v * (v + 0.0245786) - 0.000090537) / (v * (0.983729 * v + 0.4329510) + 0.238081);
  return clamp(outputMatrix * v, 0.0, 1.0);
}


vec3 toneMap(vec3 color, int mode) {
  color = max(color, vec3(0.0));
  if (mode == TONEMAP_PBR_NEUTRAL) return clamp(toneMapPbrNeutral(color), 0.0, 1.0);
  if (mode == TONEMAP_ACES) return toneMapAces(color);
  if (mode == TONEMAP_CLAMP) return clamp(color, 0.0, 1.0);
  return color;
}

// IEC 61966-2-1, and its inverse.
vec3 srgbDecode(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(pow((c + 0.055) / 1.055, vec3(2.4)), c / 12.92, lessThanEqual(c, vec3(0.04045)));
}

vec3 srgbEncode(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, 12.92 * c, lessThanEqual(c, vec3(0.0031308)));
}
