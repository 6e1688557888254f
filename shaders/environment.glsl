// Image-based lighting, as docs/shading.md "The environment" states it (I0)-(I3): the
// environment's radiance as nine SH coefficients for the diffuse term and GGX-prefiltered
// levels with the split-sum table for the specular term, computed once per environment on the
// CPU (renderer/environment); and what the sheen reads of the BRDF table, whose third channel is
// its albedo (H4, H5). Needs scene_data.glsl (frame), brdf.glsl, clearcoat.glsl and sheen.glsl.

layout(set = 0, binding = BINDING_ENVIRONMENT) uniform sampler2D environmentSpecular;
layout(set = 0, binding = BINDING_BRDF_LUT) uniform sampler2D brdfLut;

// (I0) world direction -> the map's: turned back by the environment's rotation about +Y.
vec3 environmentDirection(vec3 d) {
  float c = frame.environment.x, s = frame.environment.y;
  return vec3(c * d.x - s * d.z, d.y, s * d.x + c * d.z);
}

// The equirectangular coordinates of a map direction: phi from -Z towards +X, theta from +Y.
vec2 equirectUv(vec3 m) {
  float u = (m.x == 0.0 && m.z == 0.0) ? 0.5 : atan(m.x, -m.z) / (2.0 * PI) + 0.5;
  return vec2(u, acos(clamp(m.y, -1.0, 1.0)) / PI);
}

// E(n)/pi from the SH basis of renderer/environment/irradiance_sh.h, clamped at 0.
vec3 reflectedIrradiance(vec3 n) {
  const float c0 = 0.282094792, c1 = 0.488602512, c2 = 1.092548431, c3 = 0.315391565, c4 = 0.546274215;
  vec3 e = frame.irradianceSh[0].rgb * c0
         + frame.irradianceSh[1].rgb * (c1 * n.y) + frame.irradianceSh[2].rgb * (c1 * n.z) + frame.irradianceSh[3].rgb * (c1 * n.x)
         + frame.irradianceSh[4].rgb * (c2 * n.x * n.y) + frame.irradianceSh[5].rgb * (c2 * n.y * n.z)
         + frame.irradianceSh[6].rgb * (c3 * (3.0 * n.z * n.z - 1.0)) + frame.irradianceSh[7].rgb * (c2 * n.x * n.z)
         + frame.irradianceSh[8].rgb * (c4 * (n.x * n.x - n.y * n.y));
  return max(e, vec3(0.0));
}

// (I3) Specular occlusion from the ambient occlusion (Lagarde & de Rousiers 2014): 1 where ao is 1.
float specularOcclusion(float NdotV, float ao, float alpha) {
  return clamp(pow(NdotV + ao, exp2(-16.0 * alpha - 1.0)) - 1.0 + ao, 0.0, 1.0);
}

// The BRDF table at (NdotV, roughness): (A, B) of I2, and the sheen's albedo E_s (H4).
vec3 brdfTable(float NdotV, float roughness) { return texture(brdfLut, vec2(NdotV, roughness)).rgb; }

// P(m(R), roughness) of I2: the prefiltered levels about the mirror direction of V.
vec3 prefilteredRadiance(vec3 N, vec3 V, float roughness) {
  vec3 R = 2.0 * dot(N, V) * N - V;
  return textureLod(environmentSpecular, equirectUv(environmentDirection(R)), roughness * frame.environment.w).rgb;
}

// (K3) The f0 that gives the film's F_irid at N.V with f90 = 1, Schlick's form solved for f0,
// clamped to [0, 1] (a film darker than Schlick's floor at grazing angles would give less than 0).
vec3 iridescentF0(vec3 filmFresnel, float NdotV) {
  float x = 1.0 - NdotV;
  float x5 = min(x * x * x * x * x, 0.9999);
  return clamp((filmFresnel - x5) / (1.0 - x5), 0.0, 1.0);
}

// (I2) P(R, roughness) x (f0 A + f90 B) x so, before the intensity; f0 mixed towards the film's
// (K3). R is V mirrored about `reflectionNormal`: N, or anisotropy's bent normal (N4).
vec3 environmentSpecularTerm(vec3 N, vec3 reflectionNormal, vec3 V, Reflectance r, float roughness, float occlusion) {
  float NdotV = clamp(dot(N, V), 0.0, 1.0);
  vec2 scaleBias = brdfTable(NdotV, roughness).rg;
  vec3 f0 = mix(r.f0, iridescentF0(r.iridescence.rgb, NdotV), r.iridescence.a);
  return prefilteredRadiance(reflectionNormal, V, roughness) * (f0 * scaleBias.x + r.f90 * scaleBias.y) *
         specularOcclusion(NdotV, occlusion, roughness * roughness);
}

// (I1) + (I2): environment = intensity x (c_diff x E(N)/pi x occlusion + P(R, roughness) x (f0 A + f90 B) x so)
vec3 environmentLight(vec3 N, vec3 V, vec3 cDiff, Reflectance r, float roughness, Anisotropy an, float occlusion) {
  vec3 diffuse = cDiff * reflectedIrradiance(environmentDirection(N)) * occlusion;
  vec3 reflectionNormal = hasAnisotropy(an) ? bentNormal(N, V, an, roughness) : N;
  return frame.environment.z * (diffuse + environmentSpecularTerm(N, reflectionNormal, V, r, roughness, occlusion));
}

// (C3) The clear coat's reflection of the environment, its Fresnel left to C1's cover:
// intensity x P(R_c, roughness_c) x (A + B) x so, the lobe's I2 at f0 = f90 = 1. Needs clearcoat.glsl.
vec3 clearcoatEnvironment(Clearcoat c, vec3 V, float occlusion) {
  return frame.environment.z * environmentSpecularTerm(c.N, c.N, V, Reflectance(vec3(1.0), vec3(1.0), vec4(0.0)), c.roughness, occlusion);
}

// E_s(N.V, sheenRoughness), the sheen's directional albedo (H4), from the BRDF table.
float sheenAlbedo(Sheen s, float NdotV) { return brdfTable(NdotV, s.roughness).b; }

// (H5) What the sheen leaves to the base: 1 - max(sheenColor) x E_s(N.V).
float sheenBaseScale(Sheen s, float NdotV) { return 1.0 - max(max(s.color.r, s.color.g), s.color.b) * sheenAlbedo(s, NdotV); }

// (H4) sheen_env = intensity x sheenColor x P(m(R), sheenRoughness) x E_s(N.V) x occlusion.
vec3 sheenEnvironment(Sheen s, vec3 N, vec3 V, float occlusion) {
  float NdotV = clamp(dot(N, V), 0.0, 1.0);
  return frame.environment.z * s.color * prefilteredRadiance(N, V, s.roughness) * (sheenAlbedo(s, NdotV) * occlusion);
}
