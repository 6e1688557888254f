// KHR_materials_anisotropy, as docs/shading.md (N0)-(N4) state it: the specular lobe of the
// base stretched along a direction in the tangent plane, its roughness raised along T and kept
// across it (the extension's anisotropic GGX, which the Sample Viewer draws), and the bent
// normal its environment reflects about. Included by brdf.glsl, whose direct term takes it.

// (N0) A surface's anisotropy: its strength, T the unit direction of raised roughness in the
// shading normal's tangent plane, B = N x T the one across it.
struct Anisotropy {
  float strength;  // 0: none, the isotropic lobe (D4, D5)
  vec3 T, B;
};

const Anisotropy NO_ANISOTROPY = Anisotropy(0.0, vec3(0.0), vec3(0.0));

bool hasAnisotropy(Anisotropy a) { return a.strength > 0.0; }

// (N0) The anisotropy of `strength` along `direction` taken into N's tangent plane; none where
// the strength is 0 or the direction lies along N.
Anisotropy anisotropyAbout(vec3 N, float strength, vec3 direction) {
  vec3 T = direction - N * dot(N, direction);
  float len = length(T);
  if (strength <= 0.0 || len == 0.0) return NO_ANISOTROPY;
  T /= len;
  return Anisotropy(strength, T, cross(N, T));
}

// (N1) alpha_b = clamp(alpha, 1e-3, 1) across T, alpha_t = mix(alpha_b, 1, strength^2) along it.
vec2 anisotropicAlphas(float alpha, float strength) {
  float ab = clamp(alpha, 1e-3, 1.0);
  return vec2(mix(ab, 1.0, strength * strength), ab);
}

// (N2) D = a^2 w^2 / pi, w = a / |(alpha_b T.H, alpha_t B.H, a N.H)|^2, a = alpha_t alpha_b
float distributionGgxAnisotropic(vec3 N, vec3 H, Anisotropy an, vec2 alphas) {
  float at = alphas.x, ab = alphas.y, a = at * ab;
  vec3 f = vec3(ab * dot(an.T, H), at * dot(an.B, H), a * clamp(dot(N, H), 0.0, 1.0));
  float d = dot(f, f);
  if (d <= 0.0) return 0.0;
  float w = a / d;
  return a * w * w / PI;
}

// (N3) Vis = min(0.5 / (N.L |(alpha_t T.V, alpha_b B.V, N.V)| + N.V |(alpha_t T.L, alpha_b B.L, N.L)|), 1)
float visibilitySmithGgxAnisotropic(vec3 V, vec3 L, float NdotL, float NdotV, Anisotropy an, vec2 alphas) {
  float at = alphas.x, ab = alphas.y;
  float ggxV = NdotL * length(vec3(at * dot(an.T, V), ab * dot(an.B, V), NdotV));
  float ggxL = NdotV * length(vec3(at * dot(an.T, L), ab * dot(an.B, L), NdotL));
  float denominator = ggxV + ggxL;
  return denominator > 0.0 ? min(0.5 / denominator, 1.0) : 0.0;
}

// (N4) The normal the environment's specular term reflects V about: N bent towards the normal
// of the plane through B and V, by (1 - strength (1 - roughness))^4; N where that vanishes.
vec3 bentNormal(vec3 N, vec3 V, Anisotropy an, float roughness) {
  vec3 across = cross(cross(an.B, V), an.B);
  float bend = 1.0 - an.strength * (1.0 - roughness);
  vec3 bent = mix(across, N, bend * bend * bend * bend);
  float len = length(bent);
  return len > 0.0 ? bent / len : N;
}
