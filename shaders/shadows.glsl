// Shadows (shading.md S1-S4): the visibility of a light at a surface point, read from the
// light's shadow maps, depth maps of the opaque and masked surfaces as the light sees them
// (renderer/gpu/shadow_views.h places them), with reversed Z: a texel holds the nearest
// caster's depth, larger is nearer the light. Needs scene_data.glsl; specialisation constant
// 7 is this file's.
layout(constant_id = 7) const int SHADOW_FILTER = SHADOW_FILTER_NONE;  // SHADOW_FILTER_*

// Read by textureGather and compared here: four gathers give the PCF filter's 16 texels for
// the nine comparisons it would otherwise sample.
layout(set = 0, binding = BINDING_SHADOW_MAPS) uniform sampler2DArray shadowMaps;
layout(std430, set = 0, binding = BINDING_SHADOW_VIEWS) restrict readonly buffer ShadowViews { ShadowView shadowViews[]; };

// (S3) How far p moves along N before the look-up, in texels of the map at p: enough that the
// 4x4-texel footprint of the PCF filter stays in front of the surface that cast the map.
const float SHADOW_NORMAL_OFFSET_TEXELS = 1.5;

bool castsShadows(LightData light) { return SHADOW_FILTER != SHADOW_FILTER_NONE && light.cone.z >= 0.0; }

// (S1) The light's view that sees p: its only one, or, for six, the cube face of the axis
// along which p lies farthest from the light, in the order +X, -X, +Y, -Y, +Z, -Z.
int shadowViewOf(LightData light, vec3 p) {
  int first = int(light.cone.z);
  if (light.cone.w < 2.0) return first;
  vec3 d = p - light.positionAndType.xyz;
  vec3 a = abs(d);
  if (a.x >= a.y && a.x >= a.z) return first + (d.x >= 0.0 ? 0 : 1);
  if (a.y >= a.z) return first + (d.y >= 0.0 ? 2 : 3);
  return first + (d.z >= 0.0 ? 4 : 5);
}

// (S2) Whether p, at map depth `depth`, is lit past each of the 2x2 texels whose lower corner
// is `texel`: 1 where it is at least as near the light as the caster (reversed Z), in
// textureGather's order (x: (0, 1), y: (1, 1), z: (1, 0), w: (0, 0)). Outside the map the
// border, depth 0 (infinitely far), is lit.
vec4 litTexels(vec2 texel, vec2 size, int view, float depth) {
  vec4 casters = textureGather(shadowMaps, vec3((texel + 1.0) / size, float(view)));
  return vec4(greaterThanEqual(vec4(depth), casters));
}

// (S2) The visibility V_k of light k at p: the filter's weighted fraction of lit texels.
// (S4) "bilinear": one bilinear comparison, the four texels about p's texel position with
// weights (1 - f, f) on each axis. "pcf": nine bilinear comparisons one texel apart, equal
// weights, which add up to the 4x4 texels about it with weights (1 - f, 1, 1, f) / 3 on each axis.
float shadowVisibility(LightData light, vec3 p, vec3 N) {
  // Every view of a light has texels of one size (S3), so the offset point, which picks the
  // view, can be found first.
  vec4 texel = shadowViews[int(light.cone.z)].texel;
  float texelSize = texel.y > 0.0 ? texel.x * distance(p, light.positionAndType.xyz) : texel.x;
  vec3 q = p + N * (SHADOW_NORMAL_OFFSET_TEXELS * texelSize);
  int view = shadowViewOf(light, q);
  vec4 clip = shadowViews[view].viewProjection * vec4(q, 1.0);
  if (clip.w <= 0.0) return 1.0;  // behind a perspective light's view: nothing there casts
  vec3 ndc = clip.xyz / clip.w;
  vec2 size = vec2(texel.z);  // the view's, rather than a textureSize query a look-up
  vec2 st = vec2(ndc.x * 0.5 + 0.5, 0.5 - ndc.y * 0.5) * size - 0.5;  // the maps are drawn y up (shadow_pass.cpp)
  vec2 base = floor(st), f = st - base;
  if (SHADOW_FILTER == SHADOW_FILTER_BILINEAR) {
    vec4 lit = litTexels(base, size, view, ndc.z);
    return mix(mix(lit.w, lit.z, f.x), mix(lit.x, lit.y, f.x), f.y);
  }
  // The 4x4 block from base - 1, as four 2x2 gathers; weights (1 - f, 1) then (1, f).
  vec4 lo = vec4(1.0 - f.x, 1.0, 1.0, 1.0 - f.x), hi = vec4(1.0, f.x, f.x, 1.0);  // x weights in gather order
  vec4 wyLo = vec4(1.0, 1.0, 1.0 - f.y, 1.0 - f.y), wyHi = vec4(f.y, f.y, 1.0, 1.0);
  float lit = dot(litTexels(base - 1.0, size, view, ndc.z), lo * wyLo) +
              dot(litTexels(base + vec2(1.0, -1.0), size, view, ndc.z), hi * wyLo) +
              dot(litTexels(base + vec2(-1.0, 1.0), size, view, ndc.z), lo * wyHi) +
              dot(litTexels(base + 1.0, size, view, ndc.z), hi * wyHi);
  return lit / 9.0;
}

// direct_k of (D1) times the light's visibility V_k (S1); looked up only where the light reaches p.
vec3 shadowedDirect(LightData light, vec3 p, vec3 N, vec3 directTerm) {
  if (!castsShadows(light) || all(equal(directTerm, vec3(0.0)))) return directTerm;
  return directTerm * shadowVisibility(light, p, N);
}
