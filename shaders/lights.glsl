// Punctual lights (shading.md "Lights"): the unit vector L towards the light and the
// irradiance E on a surface facing it, with KHR_lights_punctual's range window and cone.

// win(d) = clamp(1 - (d/range)^4, 0, 1), 1 when range is 0.
float rangeWindow(float d, float range) {
  if (range <= 0.0) return 1.0;
  float r = d / range;
  float r2 = r * r;
  return clamp(1.0 - r2 * r2, 0.0, 1.0);
}

// s^2 with s = clamp((cd - cos(outer)) / (cos(inner) - cos(outer)), 0, 1).
float spotFalloff(vec3 direction, vec3 L, float cosOuter, float cosInner) {
  float cd = dot(direction, -L);
  float s = clamp((cd - cosOuter) / max(cosInner - cosOuter, 1e-7), 0.0, 1.0);
  return s * s;
}

// Returns E; writes L. minDistanceSq = (1e-4 R)^2 keeps E finite for a light on the surface.
vec3 incidentLight(LightData light, vec3 p, float minDistanceSq, out vec3 L) {
  int type = int(light.positionAndType.w);
  if (type == LIGHT_DIRECTIONAL) {
    L = -light.directionAndRange.xyz;
    return light.radianceAndTranslucencyScale.rgb;
  }
  vec3 toLight = light.positionAndType.xyz - p;
  float d = length(toLight);
  L = d > 0.0 ? toLight / d : vec3(0.0);
  vec3 E = light.radianceAndTranslucencyScale.rgb * (rangeWindow(d, light.directionAndRange.w) / max(d * d, minDistanceSq));
  if (type == LIGHT_SPOT) E *= spotFalloff(light.directionAndRange.xyz, L, light.cone.x, light.cone.y);
  return E;
}
