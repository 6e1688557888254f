#pragma once
// The C++ side of shaders/scene_data.glsl: the same structs, byte for byte (std140/std430).
#include <cstdint>

#include <glm/glm.hpp>

namespace lucent::gpu {

constexpr int kMaxTextures = 256;  // textures of one model resident at once

enum TextureSlotIndex { kSlotBaseColor, kSlotMetallicRoughness, kSlotNormal, kSlotOcclusion, kSlotEmissive, kSlotThickness, kSlotCount };
enum ThicknessMode { kThicknessNone, kThicknessConstant, kThicknessTexture, kThicknessVertex, kThicknessVolume };
// output.glsl's OUTPUT_*: how far towards the output pixel the lighting pass goes.
enum LitOutput { kOutputRadiance, kOutputDisplay, kOutputFinal };

struct TextureSlot {
  glm::ivec4 indexTexCoord{-1, 0, 0, 0};
  glm::vec4 uvRow0{1, 0, 0, 0};
  glm::vec4 uvRow1{0, 1, 0, 0};
};

struct MaterialData {
  glm::vec4 baseColorFactor{1};
  glm::vec4 emissive{0, 0, 0, -1};
  glm::vec4 pbr{1, 1, 1, 1};
  glm::vec4 translucency{0};
  glm::vec4 tint{0};
  glm::vec4 thickness{0};
  glm::vec4 volume{0};
  TextureSlot slots[kSlotCount];
};
static_assert(sizeof(MaterialData) == 7 * 16 + 6 * 48);

struct LightData {
  glm::vec4 positionType;
  glm::vec4 directionRange;
  glm::vec4 radiance;
  glm::vec4 spot;
};
static_assert(sizeof(LightData) == 64);

struct FrameData {
  glm::mat4 viewProjection;
  glm::mat4 inverseViewProjection;
  glm::vec4 eye;
  glm::vec4 forward;
  glm::vec4 ambient;
  glm::uvec4 size;
};
static_assert(sizeof(FrameData) == 192);

struct DrawConstants {
  int32_t material;
};

struct OutputConstants {
  glm::vec4 background;
  float exposureScale;
};

struct Counters {
  uint32_t tilesShaded, tilesTranslucent, lightTilePairs;
};

}  // namespace lucent::gpu
