#version 450
#extension GL_GOOGLE_include_directive : require
// Lighting pass: tile-based deferred shading as in Frostbite 2. A tile is one subgroup (on
// lavapipe's 256-bit vectors, 8 pixels of a row): it classifies itself with subgroup
// reductions: does it hold a translucent pixel, and which lights reach its bounding box;
// then every pixel sums shading.md's terms (R):
//   radiance = emission + ambient + environment + sum_k (direct_k + diffusion_k + translucency_k)
// under the sheen (H5) and the clear coat (C4) where there are,
// (direct_k shadowed by the light's shadow maps, shadows.glsl), and, unless SSAA follows, takes it on to the display (output.glsl) in the same pass.
// Tiles are subgroups, not 16x16 workgroups, because a workgroup-wide reduction needs
// barriers, which llvmpipe compiles into coroutines: they cost a third of the pass.
#extension GL_KHR_shader_subgroup_arithmetic : require
#extension GL_KHR_shader_subgroup_vote : require
#include "scene_data.glsl"
#include "normal_encoding.glsl"
#include "brdf.glsl"
#include "clearcoat.glsl"
#include "sheen.glsl"
#include "lights.glsl"
#include "translucency.glsl"
#include "environment.glsl"
#include "shadows.glsl"
#include "tonemap.glsl"
#include "output.glsl"

layout(constant_id = 0) const int LIGHT_COUNT = 1;        // lights in the scene, 1..64
layout(constant_id = 1) const bool TRANSLUCENCY = true;   // any translucent material in the scene
layout(constant_id = 2) const int AOV_MASK = 0;  // bit AOV_* set: that AOV is written (the others are not even allocated)
layout(constant_id = 3) const int TONEMAP = 0;             // TONEMAP_*
layout(constant_id = 4) const int OUTPUT = OUTPUT_FINAL;   // OUTPUT_*
layout(constant_id = 5) const bool ENVIRONMENT = false;    // image-based lighting (environment.glsl)
layout(constant_id = 6) const int LAYER = LAYER_BEAUTY;    // what the image shows: LAYER_BEAUTY or an AOV_*
// The layer target of each layer of the G-buffer (gbuffer.frag); -1: the frame lacks it.
layout(constant_id = 8) const int SPECULAR_TARGET = -1;      // the specular layer (F1)
layout(constant_id = 9) const int CLEARCOAT_TARGET = -1;     // the clear coat's (C0)
layout(constant_id = 10) const int SHEEN_TARGET = -1;        // the sheen's (H0)
layout(constant_id = 11) const int IRIDESCENCE_TARGET = -1;  // the film's (K0, K1)
layout(constant_id = 12) const int ANISOTROPY_TARGET = -1;   // the anisotropy's (N0)
const bool SPECULAR_LAYER = SPECULAR_TARGET >= 0;
const bool CLEARCOAT_LAYER = CLEARCOAT_TARGET >= 0;
const bool SHEEN_LAYER = SHEEN_TARGET >= 0;
const bool IRIDESCENCE_LAYER = IRIDESCENCE_TARGET >= 0;
const bool ANISOTROPY_LAYER = ANISOTROPY_TARGET >= 0;

layout(local_size_x = WORKGROUP_SIZE, local_size_y = WORKGROUP_SIZE) in;

layout(std430, set = 0, binding = BINDING_LIGHTS) restrict readonly buffer Lights { LightData lights[]; };
layout(set = 0, binding = BINDING_DEPTH) uniform sampler2D gbDepth;
// The G-buffer as storage images: llvmpipe loads them faster than it fetches texels. Their
// formats are the frame's precision (frame_targets.h): the build compiles this shader twice,
// once with FLOAT_GBUFFER defined (lavapipe cannot load a storage image without a format).
#ifdef FLOAT_GBUFFER
#define GBUFFER_FORMAT(displayFormat) rgba32f
#else
#define GBUFFER_FORMAT(displayFormat) displayFormat
#endif
layout(set = 0, binding = BINDING_GBUFFER + 0, GBUFFER_FORMAT(rgba16)) uniform readonly image2D gb0;
layout(set = 0, binding = BINDING_GBUFFER + 1, GBUFFER_FORMAT(rgba16)) uniform readonly image2D gb1;
layout(set = 0, binding = BINDING_GBUFFER + 2, GBUFFER_FORMAT(rgba16f)) uniform readonly image2D gb2;
layout(set = 0, binding = BINDING_GBUFFER + 3, GBUFFER_FORMAT(rgba16f)) uniform readonly image2D gb3;
layout(set = 0, binding = BINDING_GBUFFER_LAYERS, GBUFFER_FORMAT(rgba16)) uniform readonly image2D gbLayers[GBUFFER_LAYER_TARGETS];
layout(set = 0, binding = BINDING_LIT, rgba32f) uniform writeonly image2D litOut;  // what OUTPUT says
layout(set = 0, binding = BINDING_AOVS, rgba32f) uniform writeonly image2D aovOut[AOV_COUNT];
layout(std430, set = 0, binding = BINDING_COUNTERS) buffer Counters {
  uint tilesShaded;        // tiles with at least one surface pixel
  uint tilesTranslucent;   // of those, tiles that evaluated translucency
  uint lightTilePairs;     // lights that reached a tile after range culling
} counters;

vec3 worldPosition(ivec2 pixel, float depth) {
  vec2 ndc = (vec2(pixel) + 0.5) / vec2(frame.size.xy) * 2.0 - 1.0;
  ndc.y = -ndc.y;  // the G-buffer pass flips the viewport to keep y up
  vec4 p = frame.inverseViewProjection * vec4(ndc, depth, 1.0);
  return p.xyz / p.w;
}

// Whether a light's range sphere touches the tile's bounding box.
bool lightReachesTile(LightData light, vec3 boxMin, vec3 boxMax) {
  float range = light.directionAndRange.w;
  if (int(light.positionAndType.w) == LIGHT_DIRECTIONAL || range <= 0.0) return true;
  vec3 c = clamp(light.positionAndType.xyz, boxMin, boxMax);
  vec3 d = c - light.positionAndType.xyz;
  return dot(d, d) <= range * range;
}

// (C0) The clear coat at a pixel, from its layer; none (strength 0) in a frame without one.
Clearcoat clearcoatLayer(ivec2 pixel, vec3 N) {
  if (!CLEARCOAT_LAYER) return Clearcoat(0.0, 0.0, N);
  vec4 g = imageLoad(gbLayers[max(CLEARCOAT_TARGET, 0)], pixel);
  return Clearcoat(g.x, g.y, decodeNormal(g.zw));
}

// (H0) The sheen at a pixel, from its layer; none (black) in a frame without one.
Sheen sheenLayer(ivec2 pixel) {
  if (!SHEEN_LAYER) return Sheen(vec3(0.0), 0.0);
  vec4 g = imageLoad(gbLayers[max(SHEEN_TARGET, 0)], pixel);
  return Sheen(g.rgb, g.a);
}

// (N0) The anisotropy at a pixel, from its layer, T taken back into N's tangent plane (the
// layer's rounding leaves it a little out); none in a frame without one.
Anisotropy anisotropyLayer(ivec2 pixel, vec3 N) {
  if (!ANISOTROPY_LAYER) return NO_ANISOTROPY;
  vec4 g = imageLoad(gbLayers[max(ANISOTROPY_TARGET, 0)], pixel);
  return anisotropyAbout(N, g.x, decodeNormal(g.yz));
}

// What a tile needs; the same in every invocation of the subgroup.
struct Tile {
  bool surface;      // a pixel of the tile is on the model
  bool translucent;  // a pixel of the tile has a translucent material
  uvec2 lights;      // bit k: light k reaches the tile
};

// Must be called with every invocation of the subgroup active.
Tile classifyTile(bool surface, bool translucent, vec3 p) {
  Tile tile = Tile(subgroupAny(surface), subgroupAny(translucent), uvec2(0u));
  if (!tile.surface) return tile;
  const float huge = 3.0e38;
  vec3 boxMin = subgroupMin(surface ? p : vec3(huge)), boxMax = subgroupMax(surface ? p : vec3(-huge));
  uvec2 reach = uvec2(0u);
  for (uint k = gl_SubgroupInvocationID; k < uint(LIGHT_COUNT); k += gl_SubgroupSize)
    if (lightReachesTile(lights[k], boxMin, boxMax)) reach[k >> 5u] |= 1u << (k & 31u);
  tile.lights = subgroupOr(reach);
  return tile;
}

bool lightInTile(Tile tile, int k) { return (tile.lights[k >> 5] & (1u << (k & 31))) != 0u; }

void countTile(Tile tile) {
  if (!subgroupElect() || !tile.surface) return;
  atomicAdd(counters.tilesShaded, 1u);
  if (tile.translucent) atomicAdd(counters.tilesTranslucent, 1u);
  atomicAdd(counters.lightTilePairs, uint(bitCount(tile.lights.x) + bitCount(tile.lights.y)));
}

// Radiance with coverage, as far towards the output pixel as this pass takes it.
void storeLit(ivec2 pixel, vec4 radianceCoverage) {
  if (OUTPUT == OUTPUT_RADIANCE) {
    imageStore(litOut, pixel, radianceCoverage);
    return;
  }
  vec4 display = displayReferred(radianceCoverage, TONEMAP);
  imageStore(litOut, pixel, OUTPUT == OUTPUT_FINAL ? outputPixel(display, TONEMAP) : display);
}

void storeAov(int aov, ivec2 pixel, vec4 value) {
  if ((AOV_MASK & (1 << aov)) != 0) imageStore(aovOut[aov], pixel, value);
}

void writeAovs(ivec2 pixel, vec3 albedo, vec3 N, vec3 p, float depth, vec3 t, vec3 trans, vec3 dir, vec3 amb, vec3 emi) {
  storeAov(AOV_ALBEDO, pixel, vec4(albedo, 1.0));
  storeAov(AOV_NORMAL, pixel, vec4(N, 1.0));
  storeAov(AOV_POSITION, pixel, vec4(p, 1.0));
  storeAov(AOV_DEPTH, pixel, vec4(depth, 0.0, 0.0, 1.0));
  storeAov(AOV_THICKNESS, pixel, vec4(t, 1.0));
  storeAov(AOV_TRANSLUCENCY, pixel, vec4(trans, 1.0));
  storeAov(AOV_DIRECT, pixel, vec4(dir, 1.0));
  storeAov(AOV_AMBIENT, pixel, vec4(amb, 1.0));
  storeAov(AOV_EMISSION, pixel, vec4(emi, 1.0));
}

// What the image shows (scene.md output.layer): the radiance, or one of its terms, as light;
// or an input as its value. A display format encodes the pixel in sRGB after a clamp
// (TONEMAP_CLAMP at exposure 0, which the renderer sets for those), so a value is decoded
// here for the encoding to give it back.
vec3 shownLayer(vec3 radiance, vec3 albedo, vec3 N, vec3 t, vec3 trans, vec3 dir, vec3 amb, vec3 emi) {
  if (LAYER == LAYER_BEAUTY) return radiance;
  if (LAYER == AOV_TRANSLUCENCY) return trans;
  if (LAYER == AOV_DIRECT) return dir;
  if (LAYER == AOV_AMBIENT) return amb;
  if (LAYER == AOV_EMISSION) return emi;
  vec3 value = LAYER == AOV_ALBEDO ? albedo : LAYER == AOV_NORMAL ? N * 0.5 + 0.5 : t;
  return TONEMAP == TONEMAP_LINEAR ? value : srgbDecode(value);
}

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  bool inside = all(lessThan(gl_GlobalInvocationID.xy, frame.size.xy));
  float depth = inside ? texelFetch(gbDepth, pixel, 0).r : 0.0;
  bool surface = depth > 0.0;  // reversed Z: the clear value 0 is the background
  vec3 p = vec3(0.0);
  vec4 g2 = vec4(0.0);  // emission, material index: fetched once (a fetch costs llvmpipe ~1 ms a 512^2 pass)
  int materialIndex = 0;
  bool materialTranslucent = false;
  if (surface) {
    p = worldPosition(pixel, depth);
    g2 = imageLoad(gb2, pixel);
    materialIndex = int(g2.a + 0.5);
    materialTranslucent = TRANSLUCENCY && materials[materialIndex].thicknessMode != THICKNESS_NONE;
  }
  Tile tile = classifyTile(surface, materialTranslucent, p);
  countTile(tile);
  if (!inside) return;
  if (!surface) {
    storeLit(pixel, vec4(0.0));
    for (int i = 0; i < AOV_COUNT; ++i) storeAov(i, pixel, vec4(0.0));
    return;
  }

  // Only the translucency parameters are read: copying the whole MaterialData per pixel
  // costs llvmpipe more than the lighting itself.
  const TranslucencyParams params = materials[materialIndex].translucency;
  vec4 g0 = imageLoad(gb0, pixel), g1 = imageLoad(gb1, pixel);
  vec3 baseColor = g0.rgb;
  float occlusion = g0.a;
  vec3 N = decodeNormal(g1.xy);
  float metallic = g1.z, roughness = g1.w;
  vec3 emission = g2.rgb;
  if (materials[materialIndex].unlit != 0) {  // (U1) KHR_materials_unlit: its base colour, in the emission term
    storeLit(pixel, vec4(shownLayer(baseColor, baseColor, N, vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), baseColor), 1.0));
    if (AOV_MASK != 0) writeAovs(pixel, baseColor, N, p, dot(p - frame.eye, frame.forward), vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), baseColor);
    return;
  }
  vec3 V = viewVector(p);

  bool translucent = TRANSLUCENCY && tile.translucent && materialTranslucent;
  vec3 t = translucent ? imageLoad(gb3, pixel).rgb : vec3(0.0);  // local thickness, only where it is used
  vec3 wrap = translucent ? materials[materialIndex].wrap : vec3(0.0);
  bool diffuses = any(greaterThan(wrap, vec3(0.0)));
  vec3 cDiff = baseColor * (1.0 - metallic);
  vec3 cReflected = translucent ? cDiff * materials[materialIndex].diffuseScale : cDiff;  // c_diff of D3, T5, A1, I1
  // (F2); without the layer, glTF's core dielectric, whose f90 is 1 at any metallic; (K2) the film over it.
  Reflectance r = SPECULAR_LAYER ? reflectance(baseColor, metallic, imageLoad(gbLayers[max(SPECULAR_TARGET, 0)], pixel))
                                 : Reflectance(mix(CORE_DIELECTRIC.rgb, baseColor, metallic), vec3(1.0), vec4(0.0));
  if (IRIDESCENCE_LAYER) r.iridescence = imageLoad(gbLayers[max(IRIDESCENCE_TARGET, 0)], pixel);
  float alpha = roughness * roughness;
  Anisotropy anisotropy = anisotropyLayer(pixel, N);
  // (C1) the clear coat's cover; every term but its own is taken down by it (C4).
  Clearcoat coat = clearcoatLayer(pixel, N);
  bool coated = CLEARCOAT_LAYER && coat.strength > 0.0;
  float cover = coated ? clearcoatCover(coat, V) : 0.0;
  float under = 1.0 - cover;
  // (H5) the sheen's share of what reaches the base; every term of the base is taken down by it.
  Sheen sheen = sheenLayer(pixel);
  bool sheened = SHEEN_LAYER && hasSheen(sheen);
  float baseScale = sheened ? sheenBaseScale(sheen, clamp(dot(N, V), 0.0, 1.0)) : 1.0;
  float layered = under * baseScale;  // what the base's unshadowed terms keep under both layers

  // The light of the surroundings: the uniform ambient (A1) and the environment (I1, I2; H4; C3).
  vec3 ambientTerm = cReflected * frame.ambient * occlusion;
  if (ENVIRONMENT) ambientTerm += environmentLight(N, V, cReflected, r, roughness, anisotropy, occlusion);
  ambientTerm *= baseScale;
  if (ENVIRONMENT && sheened) ambientTerm += sheenEnvironment(sheen, N, V, occlusion);
  ambientTerm *= under;
  if (ENVIRONMENT && coated) ambientTerm += cover * clearcoatEnvironment(coat, V, occlusion);
  emission *= under;
  vec3 directSum = vec3(0.0), translucencySum = vec3(0.0);
  for (int k = 0; k < LIGHT_COUNT; ++k) {
    if (!lightInTile(tile, k)) continue;
    vec3 L;
    vec3 E = incidentLight(lights[k], p, frame.minLightDistanceSq, L);
    vec3 lit = direct(N, V, L, E, cReflected, r, alpha, anisotropy);
    if (sheened) lit = sheenedDirect(lit, sheen, baseScale, N, V, L, E);
    if (coated) lit = coatedDirect(lit, coat, cover, V, L, E);
    directSum += shadowedDirect(lights[k], p, N, lit);
    if (diffuses) directSum += layered * diffusion(N, L, E, cReflected, wrap);
    if (TRANSLUCENCY && translucent)
      translucencySum += layered * translucency(N, V, L, E, cDiff, t, params.power, params.distortion, params.ambient,
                                              params.scale * lights[k].radianceAndTranslucencyScale.w);
  }
  vec3 radiance = emission + ambientTerm + directSum + translucencySum;
  storeLit(pixel, vec4(min(shownLayer(radiance, baseColor, N, t, translucencySum, directSum, ambientTerm, emission),
                           vec3(3.0e38)),
                       1.0));
  if (AOV_MASK != 0)
    writeAovs(pixel, baseColor, N, p, dot(p - frame.eye, frame.forward), t,
              translucencySum, directSum, ambientTerm, emission);
}
