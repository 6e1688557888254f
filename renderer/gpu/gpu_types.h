#pragma once
// The C++ side of shaders/scene_data.glsl: the same structs, byte for byte (std140/std430),
// each vec3 on a 16-byte boundary with the scalar that follows it filling its last four bytes.
// The limits, enums and bindings both sides share are in shaders/gpu_interface.h.
#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>

#include "gpu_interface.h"

namespace lucent::gpu {

constexpr int kMaxTextures = 256;  // textures of one model resident at once

struct TextureSlot {
  glm::ivec4 indexTexCoord{-1, 0, 0, 0};  // x: the texture (-1: none), y: its texCoord set
  glm::vec4 uvRow0{1, 0, 0, 0};           // KHR_texture_transform's first two rows
  glm::vec4 uvRow1{0, 1, 0, 0};
};

struct TranslucencyParams {
  float power = 0, distortion = 0, ambient = 0, scale = 0;
};

struct MaterialData {
  glm::vec4 baseColorFactor{1};
  glm::vec3 emissive{0};
  float alphaCutoff = -1;  // < 0: opaque
  float metallic = 1, roughness = 1, normalScale = 1, occlusionStrength = 1;
  TranslucencyParams translucency;
  glm::vec3 tint{0};
  int32_t thicknessMode = THICKNESS_NONE;
  glm::vec3 wrap{0};       // shading.md T5
  float diffuseScale = 1;  // shading.md, Inputs
  glm::vec3 thickness{0};  // the constant t, or the attenuation colour (volume)
  float volumeThickness = 0;
  float attenuationDistance = 0;  // 0: unlimited
  int32_t doubleSided = 0;
  int32_t unlit = 0;               // 1: KHR_materials_unlit
  float transmission = 0;          // KHR_materials_transmission's factor
  glm::vec3 specularColor{0.04f};  // shading.md F1: f0_ior x specularColorFactor
  float specular = 1;              // F1: specularFactor
  float clearcoat = 0;             // C0: clearcoatFactor
  float clearcoatRoughness = 0;
  float clearcoatNormalScale = 1;
  int32_t alphaBlend = 0;    // 1: alphaMode BLEND, as the scene resolves it
  glm::vec3 sheenColor{0};   // H0: sheenColorFactor; black without a sheen
  float sheenRoughness = 0;  // H0: sheenRoughnessFactor
  float iridescence = 0;     // K0: iridescenceFactor; 0 without a film
  float iridescenceIor = 1.3f;
  float iridescenceThicknessMinimum = 100, iridescenceThicknessMaximum = 400;  // nm
  glm::vec2 anisotropyRotation{1, 0};                                          // N0: cos and sin of anisotropyRotation
  float anisotropy = 0;                                                        // N0: anisotropyStrength; 0 without anisotropy
  float unused = 0;
  TextureSlot slots[SLOT_COUNT];

  // Whether the dielectric's f0 and f90 are glTF's core values, 0.04 and 1 (shading.md F1), everywhere.
  bool coreSpecular() const {
    return specularColor == glm::vec3(0.04f) && specular == 1 && slots[SLOT_SPECULAR].indexTexCoord.x < 0 &&
           slots[SLOT_SPECULAR_COLOR].indexTexCoord.x < 0;
  }
  bool coated() const { return clearcoat > 0; }                // a clearcoatTexture only scales the factor
  bool sheened() const { return sheenColor != glm::vec3(0); }  // and a sheenColorTexture the colour
  bool iridescent() const { return iridescence > 0; }          // and an iridescenceTexture the factor
  bool anisotropic() const { return anisotropy > 0; }          // and an anisotropyTexture the strength
  // The G-buffer layers (GBUFFER_LAYER_*) a surface of this material needs, as bits.
  uint32_t layers() const {
    return (coreSpecular() ? 0u : 1u << GBUFFER_LAYER_SPECULAR) | (coated() ? 1u << GBUFFER_LAYER_CLEARCOAT : 0u) |
           (sheened() ? 1u << GBUFFER_LAYER_SHEEN : 0u) | (iridescent() ? 1u << GBUFFER_LAYER_IRIDESCENCE : 0u) |
           (anisotropic() ? 1u << GBUFFER_LAYER_ANISOTROPY : 0u);
  }
};
static_assert(sizeof(MaterialData) == 13 * 16 + SLOT_COUNT * 48);
static_assert(offsetof(MaterialData, tint) % 16 == 0 && offsetof(MaterialData, wrap) % 16 == 0 &&
              offsetof(MaterialData, thickness) % 16 == 0 && offsetof(MaterialData, specularColor) == 8 * 16 &&
              offsetof(MaterialData, sheenColor) == 10 * 16 && offsetof(MaterialData, anisotropyRotation) == 12 * 16 &&
              offsetof(MaterialData, slots) == 13 * 16);

// Four vec4s, as scene_data.glsl says why.
struct LightData {
  glm::vec4 positionAndType{0};               // w: LIGHT_*, as a float
  glm::vec4 directionAndRange{0};             // w: range, 0 unlimited
  glm::vec4 radianceAndTranslucencyScale{0};  // rgb: color x intensity
  glm::vec4 cone{0, 0, -1, 0};                // x: cos(outer), y: cos(inner), z: first shadow view (-1: none), w: views
};
static_assert(sizeof(LightData) == 64);

struct ShadowView {
  glm::mat4 viewProjection;  // world to the map's clip space, reversed Z
  glm::vec4 texel{0};        // x: texel size (at unit distance when perspective); y: 1 perspective; z: texels on a side
};
static_assert(sizeof(ShadowView) == 80);

struct FrameData {
  glm::mat4 viewProjection;
  glm::mat4 inverseViewProjection;
  glm::vec3 eye;
  float orthographic;
  glm::vec3 forward;
  float pointSize;  // a point's diameter in the G-buffer's pixels (point_and_line_sizes.h)
  glm::vec3 ambient;
  float minLightDistanceSq;
  glm::uvec2 size;
  uint32_t lightCount;
  uint32_t unused1;
  glm::vec4 environment;  // cos, sin of its rotation; intensity; the last mip level
  glm::vec4 irradianceSh[9];
};
static_assert(sizeof(FrameData) == 352 && offsetof(FrameData, eye) == 128 && offsetof(FrameData, size) == 176 &&
              offsetof(FrameData, irradianceSh) == 208);

struct DrawConstants {
  int32_t material;
  int32_t alphaBlend =
      0;  // the forward pass: 1 when alpha blends (alphaMode BLEND), 0 when it does not (a transmissive OPAQUE or MASK surface)
};

struct OutputConstants {
  glm::vec4 background;
  float exposureScale;
};

struct Counters {
  uint32_t tilesShaded, tilesTranslucent, lightTilePairs;
};

}  // namespace lucent::gpu
