// KHR_materials_sheen, as docs/shading.md (H0)-(H5) state it: the back-scattering of cloth
// fibres, a "Charlie" lobe (Conty and Kulla 2017) layered over the base material, which gives
// up to it what the sheen's albedo E_s reflects (H4, H5: environment.glsl, which holds the
// BRDF table whose third channel is E_s). Needs brdf.glsl.

// (H0) The sheen at a surface point.
struct Sheen {
  vec3 color;       // sheenColorFactor x its texture's rgb; black: no sheen
  float roughness;  // sheenRoughnessFactor x its texture's a
};

bool hasSheen(Sheen s) { return any(greaterThan(s.color, vec3(0.0))); }

// (H0) alpha_s = max(sheenRoughness, 1e-3)^2.
float sheenAlpha(float roughness) {
  float r = max(roughness, 1e-3);
  return r * r;
}

// (H1) D_s = (2 + 1/alpha) sin(theta_h)^(1/alpha) / (2 pi), sin^2 theta_h as |N x H|^2 (as D4 does).
float charlieDistribution(vec3 N, vec3 H, float alpha) {
  vec3 NxH = cross(N, H);
  float sin2 = min(dot(NxH, NxH), 1.0);
  return (2.0 + 1.0 / alpha) * pow(sin2, 0.5 / alpha) / (2.0 * PI);
}

// Lambda of (H2), the fit of Conty and Kulla that KHR_materials_sheen states.
float sheenLambdaFit(float x, float alpha) {
  float t = (1.0 - alpha) * (1.0 - alpha);
  float a = mix(21.5473, 25.3245, t), b = mix(3.82987, 3.32435, t), c = mix(0.19823, 0.16801, t);
  float d = mix(-1.97760, -1.27393, t), e = mix(-4.32054, -4.85967, t);
  return a / (1.0 + b * pow(x, c)) + d * x + e;
}
float sheenLambda(float cosTheta, float alpha) {
  return cosTheta < 0.5 ? exp(sheenLambdaFit(cosTheta, alpha)) : exp(2.0 * sheenLambdaFit(0.5, alpha) - sheenLambdaFit(1.0 - cosTheta, alpha));
}

// (H2) Vis_s = 1 / ((1 + Lambda(N.V) + Lambda(N.L)) 4 (N.V) (N.L)), clamped to [0, 1].
float sheenVisibility(float NdotL, float NdotV, float alpha) {
  float denominator = (1.0 + sheenLambda(NdotV, alpha) + sheenLambda(NdotL, alpha)) * (4.0 * NdotV * NdotL);
  return denominator > 0.0 ? clamp(1.0 / denominator, 0.0, 1.0) : 0.0;
}

// (H3) sheen_k = sheenColor x D_s x Vis_s x E x max(N.L, 0), before the light's visibility.
vec3 sheenDirect(Sheen s, vec3 N, vec3 V, vec3 L, vec3 E) {
  float NdotL = clamp(dot(N, L), 0.0, 1.0);
  if (NdotL <= 0.0) return vec3(0.0);
  float NdotV = clamp(dot(N, V), 0.0, 1.0);
  vec3 H = halfVector(L, V, N);
  float alpha = sheenAlpha(s.roughness);
  return s.color * E * (charlieDistribution(N, H, alpha) * sheenVisibility(NdotL, NdotV, alpha) * NdotL);
}

// (H5) for one light: the base's direct term under the sheen, and the sheen's own (H3) over it.
vec3 sheenedDirect(vec3 direct, Sheen s, float baseScale, vec3 N, vec3 V, vec3 L, vec3 E) {
  return direct * baseScale + sheenDirect(s, N, V, L, E);
}
