// Back translucency, Barré-Brisebois & Bouchard (GDC 2011), as shading.md
// "translucency_k" states it, in the units of the diffuse term:
//   (T1) vLT  = L + N x distortion              (not normalised, as in the talk)
//   (T2) x    = clamp(dot(V, -vLT), 0, 1)
//   (T3) back = x^power x scale x translucencyScale_k     (x^0 = 1, 0^0 included)
//   (T4) translucency_k = (c_diff / pi) x E x (back + ambient) x t
// and the light the medium carries past where it fell, added to direct_k, unshadowed:
//   (T5) diffusion_k = (c_diff / pi) x E x (max((dot(N, L) + wrap) / (1 + wrap), 0) - max(dot(N, L), 0))

// x^power with 0^0 = 1 and no NaN for x = 0 (GLSL's pow is undefined there).
float translucencyPower(float x, float power) {
  if (power == 0.0) return 1.0;
  return x > 0.0 ? exp2(power * log2(x)) : 0.0;
}

vec3 translucency(vec3 N, vec3 V, vec3 L, vec3 E, vec3 cDiff, vec3 t, float power, float distortion,
                  float ambient, float scale) {
  vec3 vLT = L + N * distortion;
  float x = clamp(dot(V, -vLT), 0.0, 1.0);
  float back = translucencyPower(x, power) * scale;
  return (cDiff / PI) * E * (back + ambient) * t;
}

// (T5): what wrapping the diffuse term by `wrap` (per channel) adds to D1's max(dot(N, L), 0).
// It is w (1 - dot(N, L)) / (1 + w) on the lit side, (dot(N, L) + w) / (1 + w) past the
// terminator down to dot(N, L) = -w, and never negative.
vec3 diffusion(vec3 N, vec3 L, vec3 E, vec3 cDiff, vec3 wrap) {
  float NdotL = dot(N, L);
  vec3 wrapped = max((NdotL + wrap) / (1.0 + wrap), vec3(0.0));
  return (cDiff / PI) * E * (wrapped - max(NdotL, 0.0));
}
