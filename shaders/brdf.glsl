// The glTF 2.0 metallic-roughness BRDF (glTF specification, Appendix B), as docs/shading.md
// (D1)-(D6) state it: reflectance (F2), fresnelSchlick (D2) and its iridescent mixes (K2),
// distributionGgx (D4), visibilitySmithGgx (D5), and their anisotropic forms (N2, N3). Every
// division is guarded: a degenerate input gives 0, never NaN.

const float PI = 3.14159265358979323846;

#include "anisotropy.glsl"

// The specular reflectance at normal (f0) and grazing (f90) incidence, and a thin film's
// (shading.md K0-K1): rgb F_irid, a its strength (0: no film).
struct Reflectance {
  vec3 f0, f90;
  vec4 iridescence;
};

// glTF's core dielectric, f0 0.04 and f90 1 (shading.md F1 without KHR_materials_ior or _specular).
const vec4 CORE_DIELECTRIC = vec4(vec3(0.04), 1.0);

// (F2) the dielectric's (F1: rgb f0, a f90) and the metal's (its base colour, and 1), mixed by metallic.
Reflectance reflectance(vec3 baseColor, float metallic, vec4 dielectric) {
  return Reflectance(mix(dielectric.rgb, baseColor, metallic), mix(vec3(dielectric.a), vec3(1.0), metallic), vec4(0.0));
}

// (D2) F = f0 + (f90 - f0) (1 - |V.H|)^5
vec3 fresnelSchlick(Reflectance r, float VdotH) {
  float x = 1.0 - abs(VdotH);
  float x2 = x * x;
  return r.f0 + (r.f90 - r.f0) * (x2 * x2 * x);
}

// (K2) The Fresnel of the specular lobe, D2's mixed towards the film's by its strength; and of
// the diffuse term's (1 - F), towards the film's brightest channel.
vec3 specularFresnel(Reflectance r, float VdotH) { return mix(fresnelSchlick(r, VdotH), r.iridescence.rgb, r.iridescence.a); }
vec3 diffuseFresnel(Reflectance r, float VdotH) {
  vec3 film = r.iridescence.rgb;
  return mix(fresnelSchlick(r, VdotH), vec3(max(max(film.r, film.g), film.b)), r.iridescence.a);
}

// GGX / Trowbridge-Reitz normal distribution (D4), its denominator's NdotH^2 (alpha^2 - 1) + 1
// evaluated as |N x H|^2 + (NdotH alpha)^2, the same number: near a highlight's peak of a smooth
// surface 1 - NdotH^2 cancels to nothing in single precision, |N x H|^2 does not (Filament's
// form). N and H unit vectors.
float distributionGgx(vec3 N, vec3 H, float alpha) {
  vec3 NxH = cross(N, H);
  float NdotH = clamp(dot(N, H), 0.0, 1.0);
  float d = dot(NxH, NxH) + NdotH * NdotH * alpha * alpha;
  float denominator = PI * d * d;
  return denominator > 0.0 ? alpha * alpha / denominator : 0.0;
}

// Height-correlated Smith visibility, NdotL and NdotV clamped to [0, 1].
float visibilitySmithGgx(float NdotL, float NdotV, float alpha) {
  float a2 = alpha * alpha;
  float ggxV = NdotL * sqrt(NdotV * NdotV * (1.0 - a2) + a2);
  float ggxL = NdotV * sqrt(NdotL * NdotL * (1.0 - a2) + a2);
  float denominator = ggxV + ggxL;
  return denominator > 0.0 ? 0.5 / denominator : 0.0;
}

// H = normalize(L + V), the normal N where L = -V; shared by every lobe a light meets.
vec3 halfVector(vec3 L, vec3 V, vec3 N) {
  vec3 h = L + V;
  float hl = length(h);
  return hl > 0.0 ? h / hl : N;
}

// D x Vis of the specular lobe: D4 and D5, or with anisotropy N2 and N3.
float specularDistributionVisibility(vec3 N, vec3 V, vec3 L, vec3 H, float NdotL, float NdotV, float alpha, Anisotropy an) {
  if (!hasAnisotropy(an)) return distributionGgx(N, H, alpha) * visibilitySmithGgx(NdotL, NdotV, alpha);
  vec2 alphas = anisotropicAlphas(alpha, an.strength);
  return distributionGgxAnisotropic(N, H, an, alphas) * visibilitySmithGgxAnisotropic(V, L, NdotL, NdotV, an, alphas);
}

// direct_k = (f_diffuse + f_specular) x E x max(dot(N, L), 0)
vec3 direct(vec3 N, vec3 V, vec3 L, vec3 E, vec3 cDiff, Reflectance r, float alpha, Anisotropy an) {
  float NdotL = clamp(dot(N, L), 0.0, 1.0);
  if (NdotL <= 0.0) return vec3(0.0);
  float NdotV = clamp(dot(N, V), 0.0, 1.0);
  vec3 H = halfVector(L, V, N);
  float VdotH = dot(V, H);
  vec3 fDiffuse = (1.0 - diffuseFresnel(r, VdotH)) * cDiff / PI;
  vec3 fSpecular = specularFresnel(r, VdotH) * specularDistributionVisibility(N, V, L, H, NdotL, NdotV, alpha, an);
  return (fDiffuse + fSpecular) * E * NdotL;
}
