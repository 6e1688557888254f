#pragma once
// SceneDescription: a scene (docs/scene.md) validated against schemas/scene.schema.json,
// with every default of the spec filled in. Parsing is the only way to make one, so a
// SceneDescription is always valid on its own; rules that need the model (a material match
// that selects nothing, gltfCamera out of range) are checked when it is resolved.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <glm/glm.hpp>

#include <nlohmann/json.hpp>
#include "image/image_format.h"

#include "core/bake_settings.h"
#include "core/error.h"
#include "model/model.h"

namespace lucent {

enum class Projection { Perspective, Orthographic };

struct FramingCamera {
  double azimuth = 30, elevation = 15, yfov = 35, padding = 0.05;
  Projection projection = Projection::Perspective;
  bool turntable = false;  // frame the model's vertical bounding cylinder: every azimuth alike
  bool operator==(const FramingCamera&) const = default;
};
struct ExplicitCamera {
  glm::dvec3 position{0}, target{0}, up{0, 1, 0};
  Projection projection = Projection::Perspective;
  double yfov = 40, ymag = 1;
  std::optional<double> near, far;
  bool operator==(const ExplicitCamera&) const = default;
};
struct GltfCameraRef {
  int index = 0;
  bool operator==(const GltfCameraRef&) const = default;
};
using CameraDescription = std::variant<FramingCamera, ExplicitCamera, GltfCameraRef>;

enum class LightType { Directional, Point, Spot };
struct LightDescription {
  LightType type = LightType::Point;
  glm::dvec3 position{0}, direction{0, 0, -1};
  glm::dvec3 color{1};
  double intensity = 10, range = 0;
  double innerConeAngle = 0, outerConeAngle = 45;  // degrees
  double translucencyScale = 1;
  bool castShadows = true;
  bool operator==(const LightDescription&) const = default;
};

struct ThicknessTexture {
  std::string uri;
  int texCoord = 0;
  bool operator==(const ThicknessTexture&) const = default;
};
struct ThicknessValue {
  glm::dvec3 value{1};
  bool operator==(const ThicknessValue&) const = default;
};
struct ThicknessBake {
  bake::Settings settings;  // in the model's units once read (readScene)
  bool operator==(const ThicknessBake&) const = default;
};
using ThicknessSource = std::variant<ThicknessBake, ThicknessTexture, ThicknessValue>;

struct Translucency {
  double power = 4, distortion = 0.2, ambient = 0, scale = 1;
  glm::dvec3 tint{1};
  glm::dvec3 wrap{0};       // shading.md T5, per channel in [0, 1]
  double diffuseScale = 1;  // shading.md, Inputs: c_diff's factor for a translucent material
  // Absent: the material's own thickness texture if it has one, else a bake.
  std::optional<ThicknessSource> thickness;
  bool operator==(const Translucency&) const = default;
};

struct MaterialMatch {
  enum class Kind { All, Name, Index } kind = Kind::All;
  std::string name;
  int index = 0;
  bool operator==(const MaterialMatch&) const = default;
};

// The glTF material textures a scene may replace or remove (scene.md "materials"), named as
// glTF names them; each is a member of Material (textureSlotOf).
enum class TextureSlot { BaseColor, MetallicRoughness, Normal, Occlusion, Emissive };
inline constexpr size_t kTextureSlotCount = 5;
// "baseColorTexture", ...: the slot's key in a material override.
const char* textureSlotName(TextureSlot slot);
TextureRef Material::*textureSlotOf(TextureSlot slot);

// An image the scene puts in a texture slot: sampled as the glTF's texture there was, or on
// texCoord 0 with the default sampler where there was none.
struct SceneTexture {
  std::string uri;
  std::optional<int> texCoord;  // absent: the replaced texture's
  bool operator==(const SceneTexture&) const = default;
};

struct MaterialOverride {
  MaterialMatch match;
  std::string pointer;  // "/materials/N", for errors found when the model is known
  std::optional<glm::dvec4> baseColorFactor;
  std::optional<double> metallicFactor, roughnessFactor;
  std::optional<glm::dvec3> emissiveFactor;
  std::optional<double> ior, specularFactor;  // KHR_materials_ior, KHR_materials_specular
  std::optional<glm::dvec3> specularColorFactor;
  std::optional<double> clearcoatFactor, clearcoatRoughnessFactor;  // KHR_materials_clearcoat
  std::optional<glm::dvec3> sheenColorFactor;                       // KHR_materials_sheen
  std::optional<double> sheenRoughnessFactor;
  std::optional<double> iridescenceFactor, iridescenceIor, iridescenceThicknessMinimum,
      iridescenceThicknessMaximum;                               // KHR_materials_iridescence
  std::optional<double> anisotropyStrength, anisotropyRotation;  // KHR_materials_anisotropy
  // By TextureSlot. Absent: unchanged; holds nullopt: removed; holds a value: replaced.
  std::array<std::optional<std::optional<SceneTexture>>, kTextureSlotCount> textures;
  // Absent: unchanged; holds nullopt: translucency turned off; holds a value: turned on.
  std::optional<std::optional<Translucency>> translucency;
  bool operator==(const MaterialOverride&) const = default;
};

// Image-based lighting (scene.md "environment").
struct EnvironmentDescription {
  std::optional<std::string> uri;  // absent: the built-in studio
  double intensity = 1;
  double rotation = 0;  // degrees about +Y
  bool operator==(const EnvironmentDescription&) const = default;
};

enum class Tonemap { KhrPbrNeutral, Aces, None };
enum class Antialias { None, Fxaa, Ssaa4 };
inline constexpr size_t kMaxLights = 64;  // the schema's lights maxItems; the model's beyond it are dropped

// The most pixels an image may have (limits.md): one output, or a turntable's views written as one file.
inline constexpr int64_t kMaxOutputPixels = 16777216;

struct OutputDescription {
  int width = 512, height = 512;
  std::optional<ImageFormat> format;  // absent: from the output file's extension, else png
  std::optional<int> bitDepth;        // absent: 8 for png/jpeg/webp, 32 for exr
  int quality = 90;
  glm::dvec4 background{0};
  // Whether the scene (or --background) wrote a background: a JPEG then says it drops its alpha.
  // How the scene was written, not what it is: two outputs are equal whatever it says.
  struct Written {
    bool value = false;
    bool operator==(const Written&) const { return true; }
  } backgroundWritten;
  double exposure = 0;
  Tonemap tonemap = Tonemap::KhrPbrNeutral;
  Antialias antialias = Antialias::Fxaa;
  std::vector<Aov> aovs;
  std::optional<Aov> layer;  // what the image shows; absent: beauty

  ImageFormat resolvedFormat() const { return format.value_or(ImageFormat::Png); }
  int resolvedBitDepth() const;
  EncodeOptions encoding() const { return {resolvedFormat(), resolvedBitDepth(), quality}; }
  bool operator==(const OutputDescription&) const = default;
};

// Scene-wide shadow quality (scene.md "shadows"; shading.md S1-S4).
enum class ShadowFilter { Bilinear, Pcf };
struct ShadowSettings {
  bool enabled = true;    // false: no light casts, whatever its castShadows
  int resolution = 1024;  // texels on a side of each shadow map
  ShadowFilter filter = ShadowFilter::Pcf;
  bool operator==(const ShadowSettings&) const = default;
};

struct SceneDescription {
  std::string modelUri;                    // empty when the model is named by id
  std::optional<std::string> modelId;      // the service's model store: POST /v1/models
  double metresPerUnit = 1;                // the model's unit in the world; bake lengths are already divided by it
  std::optional<std::string> variant;      // KHR_materials_variants: the one drawn, by name; absent: the default materials
  std::optional<AnimationTime> animation;  // the pose the model is loaded in; absent: its rest pose
  CameraDescription camera = FramingCamera{};
  std::optional<std::vector<LightDescription>> lights;  // absent: the model's, else the rig
  glm::dvec3 ambientColor{1};
  double ambientIntensity = 0.03;
  std::optional<EnvironmentDescription> environment = EnvironmentDescription{};  // nullopt: none (null)
  std::vector<MaterialOverride> materials;
  ShadowSettings shadows;
  OutputDescription output;
  bool operator==(const SceneDescription&) const = default;
};

// The scene schema, as shipped in schemas/scene.schema.json (embedded at build time).
const std::string& sceneSchemaText();

// The translucency presets (docs/presets.md): the schema's `x-presets` of
// /definitions/translucency/properties/preset, each a translucency object by name.
const nlohmann::json& translucencyPresets();

// `over`'s keys set into the translucency object `base`: each replaces base's, except that the
// members of a thickness bake merge into base's bake (RFC 7386) when both thicknesses are bakes.
nlohmann::json mergeTranslucency(nlohmann::json base, const nlohmann::json& over);

// A translucency object with its preset's parameters under its own keys (mergeTranslucency of
// the object over its preset, "preset" left out). Without "preset", the object itself.
nlohmann::json withPreset(const nlohmann::json& translucency);

// Parses and validates a scene. Throws InputError listing every problem at once:
// malformed JSON and numbers JSON cannot hold (1e999), each at the pointer of its value with its
// line and column, non-finite numbers, and every schema violation,
// each with its JSON pointer.
// `maxDepth` bounds the nesting of the JSON (objects and arrays).
inline constexpr int kMaxSceneDepth = 32;  // the nesting a scene may have, by default
SceneDescription parseScene(const std::string& jsonText, int maxDepth = kMaxSceneDepth);
SceneDescription parseSceneJson(const nlohmann::json& scene);

// A scene for a bare model: every default.
SceneDescription thumbnailScene(std::string modelUri, int width = 512, int height = 512);

// Checks that need the output format resolved (AOVs only with EXR, bit depth per format).
void checkOutput(const OutputDescription& output);

}  // namespace lucent
