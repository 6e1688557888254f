// KHR_materials_clearcoat, as docs/shading.md (C0)-(C4) state it: a clear dielectric coat
// (ior 1.5) over the whole material, a second GGX lobe with its own roughness and normal, that
// takes from everything under it the share its Fresnel reflects. Needs brdf.glsl.

// (C0) The coat at a surface point.
struct Clearcoat {
  float strength;   // clearcoatFactor x its texture's r; 0: no coat
  float roughness;  // clearcoatRoughnessFactor x its texture's g
  vec3 N;           // its normal: its own normal map's, else the interpolated normal
};

// (C1) cover = clearcoat x (0.04 + 0.96 (1 - N_c.V)^5): what the coat reflects towards V, and
// takes from what is under it.
float clearcoatCover(Clearcoat c, vec3 V) {
  float x = 1.0 - clamp(dot(c.N, V), 0.0, 1.0);
  float x2 = x * x;
  return c.strength * (0.04 + 0.96 * (x2 * x2 * x));
}

// (C2) coat_k = D(N_c.H) x Vis(N_c.L, N_c.V) x E x max(N_c.L, 0), at alpha_c = roughness_c^2:
// the coat's lobe without its Fresnel, which C1's cover carries.
vec3 clearcoatDirect(Clearcoat c, vec3 V, vec3 L, vec3 E) {
  float NdotL = clamp(dot(c.N, L), 0.0, 1.0);
  if (NdotL <= 0.0) return vec3(0.0);
  float NdotV = clamp(dot(c.N, V), 0.0, 1.0);
  vec3 H = halfVector(L, V, c.N);
  float alpha = c.roughness * c.roughness;
  return E * (distributionGgx(c.N, H, alpha) * visibilitySmithGgx(NdotL, NdotV, alpha) * NdotL);
}

// (C4) for one light: the direct term under the coat, and the coat's own (C2) over it.
vec3 coatedDirect(vec3 direct, Clearcoat c, float cover, vec3 V, vec3 L, vec3 E) {
  return direct * (1.0 - cover) + cover * clearcoatDirect(c, V, L, E);
}
