#version 450
#extension GL_GOOGLE_include_directive : require
// Forward pass, fragment stage: the surfaces that are blended over what is behind them
// (alphaMode BLEND, KHR_materials_transmission), drawn after deferred lighting back to front,
// as Filament and Frostbite draw their transparent objects, lit by the same lights and
// environment (shading.md "Blended surfaces", B1-B3). Dual-source blending:
//   destination = radiance + destination x transmittance   (per channel; alpha: coverage)
#include "scene_data.glsl"
#include "brdf.glsl"
#include "clearcoat.glsl"
#include "sheen.glsl"
#include "iridescence.glsl"
#include "material_inputs.glsl"
#include "lights.glsl"
#include "translucency.glsl"
#include "environment.glsl"
#include "shadows.glsl"

layout(constant_id = 5) const int LIGHT_COUNT = 0;
layout(constant_id = 6) const bool ENVIRONMENT = false;

layout(std430, set = 0, binding = BINDING_LIGHTS) restrict readonly buffer Lights { LightData lights[]; };

layout(location = 0, index = 0) out vec4 radiance;       // rgb: (B2); a: coverage 1 - mean(transmittance)
layout(location = 0, index = 1) out vec4 transmittance;  // rgb: (B3); a: its mean

// (B2) The surface's own light, the terms of (R) with its diffuse part scaled by what it does
// not transmit, under its sheen (H5; `baseScale`, 1 without a sheen) and its clear coat (C4;
// `cover` of C1, 0 without a coat).
vec3 surfaceRadiance(MaterialData m, Surface s, vec3 V, Reflectance r, float transmission, float baseScale, float cover) {
  if (m.unlit != 0) return s.baseColor.rgb;  // (U1)
  bool translucent = m.thicknessMode != THICKNESS_NONE;
  bool coated = cover > 0.0;
  bool sheened = hasSheen(s.sheen);
  vec3 t = translucent ? localThickness(m) : vec3(0.0);
  vec3 cDiff = s.baseColor.rgb * (1.0 - s.metallic) * (1.0 - transmission);
  vec3 cReflected = translucent ? cDiff * m.diffuseScale : cDiff;  // c_diff of D3, T5, A1, I1
  float alpha = s.roughness * s.roughness;
  vec3 base = cReflected * frame.ambient * s.occlusion;  // what the sheen and the coat cover, but the direct terms
  vec3 sheenLight = vec3(0.0);                           // the sheen's own, under the coat, but its direct terms
  vec3 coat = vec3(0.0);                                 // the coat's own light, but its direct terms
  if (ENVIRONMENT) {
    base += environmentLight(s.N, V, cReflected, r, s.roughness, s.anisotropy, s.occlusion);
    if (sheened) sheenLight = sheenEnvironment(s.sheen, s.N, V, s.occlusion);
    if (coated) coat = clearcoatEnvironment(s.coat, V, s.occlusion);
  }
  vec3 directs = vec3(0.0);  // each light's direct term, the sheen's and the coat's, split at the layers, then shadowed
  for (int k = 0; k < LIGHT_COUNT; ++k) {
    vec3 L;
    vec3 E = incidentLight(lights[k], inPosition, frame.minLightDistanceSq, L);
    vec3 lit = direct(s.N, V, L, E, cReflected, r, alpha, s.anisotropy);
    if (sheened) lit = sheenedDirect(lit, s.sheen, baseScale, s.N, V, L, E);
    if (coated) lit = coatedDirect(lit, s.coat, cover, V, L, E);
    directs += shadowedDirect(lights[k], inPosition, s.N, lit);
    if (translucent)
      base += diffusion(s.N, L, E, cReflected, m.wrap) +
              translucency(s.N, V, L, E, cDiff, t, m.translucency.power, m.translucency.distortion, m.translucency.ambient,
                           m.translucency.scale * lights[k].radianceAndTranslucencyScale.w);
  }
  return (s.emission + base * baseScale + sheenLight) * (1.0 - cover) + cover * coat + directs;
}

void main() {
  MaterialData m = materials[draw.material];
  Surface s = materialSurface(m);
  vec3 V = viewVector(inPosition);
  float transmission = m.transmission * SAMPLE_SLOT(m, SLOT_TRANSMISSION, vec4(1.0)).r;
  // glTF: alpha blends only under alphaMode BLEND; MASK cuts, OPAQUE ignores it.
  if (m.alphaCutoff >= 0.0 && s.baseColor.a < m.alphaCutoff) discard;
  float a = draw.alphaBlend != 0 ? clamp(s.baseColor.a, 0.0, 1.0) : 1.0;
  // (B3) a thin transmissive surface passes the base colour's share of what is behind it
  // that Fresnel (and its sheen's and clear coat's) does not reflect, through its volume's
  // Beer-Lambert attenuation if it has one; alpha lets the rest through untouched.
  Reflectance r = reflectance(s.baseColor.rgb, s.metallic, s.dielectric);
  r.iridescence = s.iridescence;  // (K2)
  float NdotV = clamp(dot(s.N, V), 0.0, 1.0);
  float baseScale = hasSheen(s.sheen) ? sheenBaseScale(s.sheen, NdotV) : 1.0;  // (H5)
  float cover = s.coat.strength > 0.0 ? clearcoatCover(s.coat, V) : 0.0;     // (C1)
  vec3 passed = transmission * (1.0 - s.metallic) * s.baseColor.rgb * (1.0 - specularFresnel(r, NdotV)) * baseScale * (1.0 - cover);
  if (m.thicknessMode == THICKNESS_VOLUME) passed *= volumeAttenuation(m);
  vec3 t = clamp(vec3(1.0 - a) + a * passed, 0.0, 1.0);
  float meanT = (t.r + t.g + t.b) / 3.0;
  radiance = vec4(min(a * surfaceRadiance(m, s, V, r, transmission, baseScale, cover), vec3(3.0e38)), 1.0 - meanT);
  transmittance = vec4(t, meanT);
}
