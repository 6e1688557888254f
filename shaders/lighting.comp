#version 450
#extension GL_GOOGLE_include_directive : require
// Lighting pass: one 16x16 workgroup per screen tile (tile-based deferred shading as in
// Frostbite 2). The tile first classifies itself: does it hold a translucent pixel, and
// which lights reach its bounding box; then every pixel sums shading.md's four terms:
//   radiance = emission + ambient + sum_k (direct_k + translucency_k)
#include "scene_data.glsl"
#include "normal_encoding.glsl"
#include "brdf.glsl"
#include "lights.glsl"
#include "translucency.glsl"

layout(constant_id = 0) const int LIGHT_COUNT = 1;        // lights in the scene, 1..64
layout(constant_id = 1) const bool TRANSLUCENCY = true;   // any translucent material in the scene
layout(constant_id = 2) const bool WRITE_AOVS = false;

layout(local_size_x = 16, local_size_y = 16) in;

layout(std430, set = 0, binding = 3) readonly buffer Lights { LightData lights[]; };
layout(set = 0, binding = 4) uniform sampler2D gbDepth;
layout(set = 0, binding = 5) uniform sampler2D gb0;
layout(set = 0, binding = 6) uniform sampler2D gb1;
layout(set = 0, binding = 7) uniform sampler2D gb2;
layout(set = 0, binding = 8) uniform sampler2D gb3;
layout(set = 0, binding = 9, rgba32f) uniform writeonly image2D radianceOut;
layout(set = 0, binding = 10, rgba32f) uniform writeonly image2D aovOut[9];
layout(std430, set = 0, binding = 11) buffer Counters {
  uint tilesShaded;        // tiles with at least one surface pixel
  uint tilesTranslucent;   // of those, tiles that evaluated translucency
  uint lightTilePairs;     // lights that reached a tile after range culling
} counters;

const int AOV_ALBEDO = 0, AOV_NORMAL = 1, AOV_POSITION = 2, AOV_DEPTH = 3, AOV_THICKNESS = 4,
          AOV_TRANSLUCENCY = 5, AOV_DIRECT = 6, AOV_AMBIENT = 7, AOV_EMISSION = 8;

shared uint tileSurface;
shared uint tileTranslucent;
shared uint tileMin[3];
shared uint tileMax[3];
shared uint tileLights[2];  // bit k: light k reaches this tile

// Order-preserving float <-> uint, for atomicMin/Max on positions.
uint orderedBits(float f) {
  uint u = floatBitsToUint(f);
  return (u & 0x80000000u) != 0u ? ~u : u | 0x80000000u;
}
float fromOrderedBits(uint u) {
  return uintBitsToFloat((u & 0x80000000u) != 0u ? u & 0x7fffffffu : ~u);
}

vec3 worldPosition(ivec2 pixel, float depth) {
  vec2 ndc = (vec2(pixel) + 0.5) / vec2(frame.size.xy) * 2.0 - 1.0;
  ndc.y = -ndc.y;  // the G-buffer pass flips the viewport to keep y up
  vec4 p = frame.inverseViewProjection * vec4(ndc, depth, 1.0);
  return p.xyz / p.w;
}

vec3 viewVector(vec3 p) {
  if (frame.eye.w != 0.0) return -frame.forward.xyz;
  vec3 v = frame.eye.xyz - p;
  float len = length(v);
  return len > 0.0 ? v / len : -frame.forward.xyz;
}

// Whether a light's range sphere touches the tile's bounding box.
bool lightReachesTile(LightData light, vec3 boxMin, vec3 boxMax) {
  float range = light.directionRange.w;
  if (int(light.positionType.w) == LIGHT_DIRECTIONAL || range <= 0.0) return true;
  vec3 c = clamp(light.positionType.xyz, boxMin, boxMax);
  vec3 d = c - light.positionType.xyz;
  return dot(d, d) <= range * range;
}

bool lightInTile(int k) { return (tileLights[k >> 5] & (1u << (k & 31))) != 0u; }

void writeAovs(ivec2 pixel, vec3 albedo, vec3 N, vec3 p, float depth, vec3 t, vec3 trans, vec3 dir, vec3 amb, vec3 emi) {
  imageStore(aovOut[AOV_ALBEDO], pixel, vec4(albedo, 1.0));
  imageStore(aovOut[AOV_NORMAL], pixel, vec4(N, 1.0));
  imageStore(aovOut[AOV_POSITION], pixel, vec4(p, 1.0));
  imageStore(aovOut[AOV_DEPTH], pixel, vec4(depth, 0.0, 0.0, 1.0));
  imageStore(aovOut[AOV_THICKNESS], pixel, vec4(t, 1.0));
  imageStore(aovOut[AOV_TRANSLUCENCY], pixel, vec4(trans, 1.0));
  imageStore(aovOut[AOV_DIRECT], pixel, vec4(dir, 1.0));
  imageStore(aovOut[AOV_AMBIENT], pixel, vec4(amb, 1.0));
  imageStore(aovOut[AOV_EMISSION], pixel, vec4(emi, 1.0));
}

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  bool inside = all(lessThan(gl_GlobalInvocationID.xy, frame.size.xy));
  if (gl_LocalInvocationIndex == 0u) {
    tileSurface = 0u;
    tileTranslucent = 0u;
    for (int i = 0; i < 3; ++i) { tileMin[i] = 0xffffffffu; tileMax[i] = 0u; }
    tileLights[0] = 0u;
    tileLights[1] = 0u;
  }
  barrier();

  float depth = inside ? texelFetch(gbDepth, pixel, 0).r : 0.0;
  bool surface = depth > 0.0;  // reversed Z: the clear value 0 is the background
  vec3 p = vec3(0.0);
  vec4 g2 = vec4(0.0);  // emission, material index: fetched once (a fetch costs llvmpipe ~1 ms a 512^2 pass)
  int materialIndex = 0;
  if (surface) {
    p = worldPosition(pixel, depth);
    g2 = texelFetch(gb2, pixel, 0);
    materialIndex = int(g2.a + 0.5);
    atomicOr(tileSurface, 1u);
    if (TRANSLUCENCY && int(materials[materialIndex].tint.w) != THICKNESS_NONE) atomicOr(tileTranslucent, 1u);
    for (int i = 0; i < 3; ++i) {
      atomicMin(tileMin[i], orderedBits(p[i]));
      atomicMax(tileMax[i], orderedBits(p[i]));
    }
  }
  barrier();

  if (tileSurface != 0u) {
    vec3 boxMin = vec3(fromOrderedBits(tileMin[0]), fromOrderedBits(tileMin[1]), fromOrderedBits(tileMin[2]));
    vec3 boxMax = vec3(fromOrderedBits(tileMax[0]), fromOrderedBits(tileMax[1]), fromOrderedBits(tileMax[2]));
    for (uint k = gl_LocalInvocationIndex; k < uint(LIGHT_COUNT); k += 256u)
      if (lightReachesTile(lights[k], boxMin, boxMax)) atomicOr(tileLights[k >> 5], 1u << (k & 31u));
  }
  barrier();
  if (gl_LocalInvocationIndex == 0u && tileSurface != 0u) {
    atomicAdd(counters.tilesShaded, 1u);
    if (tileTranslucent != 0u) atomicAdd(counters.tilesTranslucent, 1u);
    atomicAdd(counters.lightTilePairs, uint(bitCount(tileLights[0]) + bitCount(tileLights[1])));
  }
  if (!inside) return;
  if (!surface) {
    imageStore(radianceOut, pixel, vec4(0.0));
    if (WRITE_AOVS)
      for (int i = 0; i < 9; ++i) imageStore(aovOut[i], pixel, vec4(0.0));
    return;
  }

  // Only the translucency parameters are read: copying the whole MaterialData per pixel
  // costs llvmpipe more than the lighting itself.
  const vec4 translucencyParams = materials[materialIndex].translucency;
  const bool materialTranslucent = int(materials[materialIndex].tint.w) != THICKNESS_NONE;
  vec4 g0 = texelFetch(gb0, pixel, 0), g1 = texelFetch(gb1, pixel, 0);
  vec3 baseColor = g0.rgb;
  float occlusion = g0.a;
  vec3 N = decodeNormal(g1.xy);
  float metallic = g1.z, roughness = g1.w;
  vec3 emission = g2.rgb;
  vec3 V = viewVector(p);

  vec3 cDiff = baseColor * (1.0 - metallic);
  vec3 f0 = mix(vec3(0.04), baseColor, metallic);
  float alpha = roughness * roughness;

  vec3 ambientTerm = cDiff * frame.ambient.rgb * occlusion;
  vec3 directSum = vec3(0.0), translucencySum = vec3(0.0);
  bool translucent = TRANSLUCENCY && tileTranslucent != 0u && materialTranslucent;
  vec3 t = translucent ? texelFetch(gb3, pixel, 0).rgb : vec3(0.0);  // local thickness, only where it is used
  for (int k = 0; k < LIGHT_COUNT; ++k) {
    if (!lightInTile(k)) continue;
    vec3 L;
    vec3 E = incidentLight(lights[k], p, frame.ambient.w, L);
    directSum += direct(N, V, L, E, cDiff, f0, alpha);
    if (TRANSLUCENCY && translucent)
      translucencySum += translucency(N, V, L, E, cDiff, t, translucencyParams.x, translucencyParams.y, translucencyParams.z,
                                      translucencyParams.w * lights[k].radiance.w);
  }
  vec3 radiance = emission + ambientTerm + directSum + translucencySum;
  imageStore(radianceOut, pixel, vec4(min(radiance, vec3(3.0e38)), 1.0));
  if (WRITE_AOVS)
    writeAovs(pixel, baseColor, N, p, dot(p - frame.eye.xyz, frame.forward.xyz), translucent ? t : vec3(0.0),
              translucencySum, directSum, ambientTerm, emission);
}
