#pragma once
// ResolvedScene: a SceneDescription applied to a Model. The camera is placed, the lights
// are in world space with their irradiance terms, every material has its final factors
// and, when translucent, where its local thickness comes from. Pure CPU data: the GPU
// pipeline and the double-precision reference in tests/ both start from it.
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "model/model.h"
#include "scene/scene_description.h"

namespace lucent {

struct Camera {
  glm::dvec3 eye{0}, forward{0, 0, -1}, up{0, 1, 0};
  Projection projection = Projection::Perspective;
  double yfov = 0.6;  // radians, perspective
  double ymag = 1;    // half height, orthographic
  double near = 0.1, far = 100;
  int width = 512, height = 512;
  glm::dmat4 view() const;
  glm::dmat4 projectionMatrix() const;  // Vulkan clip space, reversed Z (near -> 1, far -> 0)
  glm::dmat4 viewProjection() const { return projectionMatrix() * view(); }
};

struct Light {
  LightType type = LightType::Point;
  glm::dvec3 position{0};
  glm::dvec3 direction{0, 0, -1};  // unit; where the light travels
  glm::dvec3 radiantColor{1};      // color x intensity
  double range = 0;
  double cosOuter = 0, cosInner = 1;  // spot
  double translucencyScale = 1;
  bool castShadows = true;  // the scene's castShadows, and shadows.enabled
};

enum class ThicknessKind { Constant, Texture, Vertex, Volume, Bake };

struct ResolvedTranslucency {
  double power = 4, distortion = 0.2, ambient = 0, scale = 1;
  glm::dvec3 tint{1};
  glm::dvec3 wrap{0};       // the scene's (T5); LUCENT_materials_translucency carries none
  double diffuseScale = 1;  // the scene's (shading.md, Inputs); the glTF extension carries none
  ThicknessKind thickness = ThicknessKind::Constant;
  glm::dvec3 constant{1};
  TextureRef texture;           // model texture (Texture from the glTF, Volume); a scene's map: its texCoord alone
  std::string sceneTextureUri;  // Texture named by the scene
  bake::Settings bake;
  std::string pointer;  // where the thickness was chosen, for errors
};

struct ResolvedMaterial {
  Material base;  // the glTF material with the scene's factor overrides applied, its removed textures gone
  // By TextureSlot: the image the scene puts in the slot (read through the scene's files),
  // sampled on the slot's TextureRef in `base`; empty: the glTF's texture, if any.
  std::array<std::string, kTextureSlotCount> sceneTextureUris;
  std::optional<ResolvedTranslucency> translucency;
  // Whether the forward pass blends it over what is behind (drawnBlended), with its textures.
  bool drawnBlended(const Primitive& p) const {
    return lucent::drawnBlended(p, base, !sceneTextureUris[size_t(TextureSlot::BaseColor)].empty());
  }
};

// The environment lighting the model (shading.md I1, I2); absent when the scene has none or
// its intensity is 0.
struct ResolvedEnvironment {
  std::string uri;  // empty: the built-in studio
  double intensity = 1;
  double rotation = 0;  // radians about +Y
};

struct ResolvedScene {
  Camera camera;
  std::vector<Light> lights;
  glm::dvec3 ambient{0.03};
  std::optional<ResolvedEnvironment> environment;
  std::vector<ResolvedMaterial> materials;  // parallel to Model::materials
  double minLightDistance = 1e-4;           // 1e-4 x bounding radius (shading.md)
  ShadowSettings shadows;                   // resolution and filter; whether a light casts is its castShadows
  OutputDescription output;
  bool anyTranslucent() const;
};

// Throws InputError for rules that need the model: a match that selects nothing,
// gltfCamera out of range, a variant the model has not.
ResolvedScene resolveScene(const SceneDescription& scene, const Model& model);

// The model's KHR_materials_variants by name, quoted: "'midnight', 'beach', 'street'".
std::string variantList(const Model& model);
// What a scene may choose of the model: its variants and its animations, as `lucent validate`
// lists them ("variants (model.variant) 'a', 'b'; animations (model.animation) 0 'walk' (0-1 s)");
// empty for a model with neither.
std::string modelChoices(const Model& model);

// The default light rig of the README: a key and a back light behind the model as seen from
// the camera, and a fill when no environment lights the model (the environment fills).
std::vector<Light> defaultRig(const Camera& camera, const Bounds& bounds, bool environmentLit);

}  // namespace lucent
