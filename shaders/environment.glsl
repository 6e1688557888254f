// Image-based lighting, as docs/shading.md "The environment" states it (I0)-(I3): the
// environment's radiance as nine SH coefficients for the diffuse term and GGX-prefiltered
// levels with the split-sum table for the specular term, computed once per environment on the
// CPU (renderer/environment). Needs scene_data.glsl (frame), brdf.glsl and clearcoat.glsl.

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

// (I2) P(R, roughness) x (f0 A + f90 B) x so, before the intensity.
vec3 environmentSpecularTerm(vec3 N, vec3 V, Reflectance r, float roughness, float occlusion) {
  float NdotV = clamp(dot(N, V), 0.0, 1.0);
  vec3 R = 2.0 * dot(N, V) * N - V;
  vec3 prefiltered = textureLod(environmentSpecular, equirectUv(environmentDirection(R)), roughness * frame.environment.w).rgb;
  vec2 scaleBias = texture(brdfLut, vec2(NdotV, roughness)).rg;
  return prefiltered * (r.f0 * scaleBias.x + r.f90 * scaleBias.y) * specularOcclusion(NdotV, occlusion, roughness * roughness);
}

// (I1) + (I2): environment = intensity x (c_diff x E(N)/pi x occlusion + P(R, roughness) x (f0 A + f90 B) x so)
vec3 environmentLight(vec3 N, vec3 V, vec3 cDiff, Reflectance r, float roughness, float occlusion) {
  vec3 diffuse = cDiff * reflectedIrradiance(environmentDirection(N)) * occlusion;
  return frame.environment.z * (diffuse + environmentSpecularTerm(N, V, r, roughness, occlusion));
}

// (C3) The clear coat's reflection of the environment, its Fresnel left to C1's cover:
// intensity x P(R_c, roughness_c) x (A + B) x so, the lobe's I2 at f0 = f90 = 1. Needs clearcoat.glsl.
vec3 clearcoatEnvironment(Clearcoat c, vec3 V, float occlusion) {
  return frame.environment.z * environmentSpecularTerm(c.N, V, Reflectance(vec3(1.0), vec3(1.0)), c.roughness, occlusion);
}
