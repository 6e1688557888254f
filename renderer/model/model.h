#pragma once
// Model: a glTF 2.0 asset loaded once: one vertex and index array for the whole default scene
// (strips and fans turned into lists), each geometry in it once however many nodes place it,
// and the instances that place it in world space; its materials, textures (still encoded:
// decoded only when a drawn material uses them), punctual lights, cameras and bounds. Plain
// data, no Vulkan: the baker reads the same arrays (flattened by the instances).
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <glm/glm.hpp>

namespace lucent {

struct Vertex {
  glm::vec3 position;
  glm::vec3 normal;
  glm::vec4 tangent;  // w = handedness; all zero when the mesh has none
  glm::vec2 uv0, uv1;
  glm::vec4 color;      // COLOR_0, white without
  glm::vec3 thickness;  // _THICKNESS, 1 without
};

// glTF's sampler values (glTF 2.0 section 5.26), as the file stores them.
enum GltfFilter : int {
  kGltfNearest = 9728,
  kGltfLinear = 9729,
  kGltfNearestMipmapNearest = 9984,
  kGltfLinearMipmapNearest = 9985,
  kGltfNearestMipmapLinear = 9986,
  kGltfLinearMipmapLinear = 9987,
};
enum GltfWrap : int { kGltfClampToEdge = 33071, kGltfMirroredRepeat = 33648, kGltfRepeat = 10497 };

struct SamplerState {
  int magFilter = 0, minFilter = 0;  // GltfFilter; 0 = unset (linear, trilinear)
  int wrapS = kGltfRepeat, wrapT = kGltfRepeat;
  auto operator<=>(const SamplerState&) const = default;  // also ==
  // Unset, or one of the four mipmapped filters: without mipmaps, level 0 alone is sampled.
  bool mipmapped() const { return minFilter == 0 || minFilter >= kGltfNearestMipmapNearest; }
};

struct TextureRef {
  int texture = -1;  // index into Model::textures; -1 = none
  int texCoord = 0;
  glm::mat3 uvTransform{1.0f};  // KHR_texture_transform
  explicit operator bool() const { return texture >= 0; }
};

struct ModelTexture {
  int image = -1;
  SamplerState sampler;
};

struct ModelImage {
  std::string name;              // for errors
  std::vector<uint8_t> encoded;  // PNG or JPEG bytes
};

enum class AlphaMode { Opaque, Mask, Blend };

struct VolumeThickness {  // KHR_materials_volume
  float thicknessFactor = 0;
  TextureRef thicknessTexture;
  float attenuationDistance = 0;  // 0 = unlimited
  glm::vec3 attenuationColor{1};
};

struct MaterialTranslucency {  // LUCENT_materials_translucency
  float power = 4, distortion = 0.2f, ambient = 0, scale = 1;
  glm::vec3 tint{1};
  TextureRef thicknessTexture;
};

inline constexpr size_t kMaxVariants = 4096;  // KHR_materials_variants a model may name (limits.md)

struct Material {
  std::string name;
  glm::vec4 baseColorFactor{1};
  float metallicFactor = 1, roughnessFactor = 1;
  glm::vec3 emissiveFactor{0};
  float emissiveStrength = 1;
  float normalScale = 1, occlusionStrength = 1;
  TextureRef baseColor, metallicRoughness, normal, occlusion, emissive;
  AlphaMode alphaMode = AlphaMode::Opaque;
  float alphaCutoff = 0.5f;
  bool doubleSided = false;
  bool unlit = false;      // KHR_materials_unlit: drawn as its base colour, no light
  float transmission = 0;  // KHR_materials_transmission: transmissionFactor (x transmissionTexture.r)
  TextureRef transmissionTexture;
  float ior = 1.5f;  // KHR_materials_ior: the dielectric's f0 is ((ior - 1) / (ior + 1))^2 (shading.md F1)
  // KHR_materials_specular: the dielectric's specular strength (x specularTexture.a) and f0
  // colour (x specularColorTexture.rgb, sRGB), shading.md F1-F2.
  float specularFactor = 1;
  glm::vec3 specularColorFactor{1};
  TextureRef specularTexture, specularColorTexture;
  // KHR_materials_clearcoat (shading.md C0-C4): the coat's strength (x clearcoatTexture.r; 0,
  // the default, is no coat), roughness (x clearcoatRoughnessTexture.g) and normal map.
  float clearcoatFactor = 0, clearcoatRoughnessFactor = 0, clearcoatNormalScale = 1;
  TextureRef clearcoatTexture, clearcoatRoughnessTexture, clearcoatNormalTexture;
  // KHR_materials_sheen (shading.md H0-H5): the sheen's colour (x sheenColorTexture.rgb, sRGB;
  // black, the default, is no sheen) and roughness (x sheenRoughnessTexture.a).
  glm::vec3 sheenColorFactor{0};
  float sheenRoughnessFactor = 0;
  TextureRef sheenColorTexture, sheenRoughnessTexture;
  // KHR_materials_iridescence (shading.md K0-K3): the thin film's strength (x iridescenceTexture.r;
  // 0, the default, is no film), index, and thickness in nm, from the minimum to the maximum by
  // iridescenceThicknessTexture.g (the maximum without it).
  float iridescenceFactor = 0, iridescenceIor = 1.3f, iridescenceThicknessMinimum = 100, iridescenceThicknessMaximum = 400;
  TextureRef iridescenceTexture, iridescenceThicknessTexture;
  // KHR_materials_anisotropy (shading.md N0-N3): the strength (x anisotropyTexture.b; 0, the
  // default, is none) and the rotation of its direction from the tangent, radians counter-clockwise;
  // the texture's rg is the direction in tangent space.
  float anisotropyStrength = 0, anisotropyRotation = 0;
  TextureRef anisotropyTexture;

  std::optional<VolumeThickness> volume;
  std::optional<MaterialTranslucency> translucency;
  // The glTF material this one copies, where the loader gave primitives of one material whose
  // KHR_materials_variants mappings differ a copy each (Model::variantMaterials); -1 otherwise.
  int copyOf = -1;
};

// Where a geometry is drawn: its vertices' frame to world space. A primitive placed once has
// its placement applied to its vertices by the loader, in double precision, and is drawn at
// the identity (Model::instances[0]); one placed several times keeps its vertices in its own
// frame and is drawn at each of its instances (instanced draws: memory follows the file, not
// the node count).
struct Instance {
  glm::mat4 world{1.0f};         // positions; its upper 3x3, tangents
  glm::mat3 normalMatrix{1.0f};  // normals: the inverse transpose of world's upper 3x3
  float handedness = 1;          // -1 where world mirrors: a tangent frame's w flips with it
};

struct Primitive {
  uint32_t firstIndex = 0, indexCount = 0;
  // The vertices its indices name (a geometry's, shared with every primitive that draws it).
  uint32_t firstVertex = 0, vertexCount = 0;
  uint32_t firstInstance = 0, instanceCount = 1;  // in Model::instances: where it is drawn
  int material = 0;                               // index into Model::materials (a default material is appended when needed)
  bool hasTangents = false, hasUv0 = false, hasUv1 = false, hasThickness = false, hasColor = false;
  int gltfMesh = -1, gltfPrimitive = -1;  // where it came from; a mesh that several nodes use appears once per node
};

// Whether the forward pass draws `p` with material `m` (the material as the scene leaves it),
// blended over what is behind it: transmissive, or alphaMode BLEND with an alpha that can be
// below 1 (a factor below 1, a base colour texture, or vertex colours). A BLEND surface whose
// alpha is 1 everywhere is opaque, and the G-buffer draws it. `sceneBaseColor`: a scene puts
// a base colour texture in the material's slot (ResolvedMaterial::sceneTextureUris).
inline bool drawnBlended(const Primitive& p, const Material& m, bool sceneBaseColor = false) {
  return m.transmission > 0 ||
         (m.alphaMode == AlphaMode::Blend && (m.baseColorFactor.a < 1 || m.baseColor || sceneBaseColor || p.hasColor));
}

struct PunctualLight {
  enum class Type { Directional, Point, Spot } type = Type::Point;
  glm::dvec3 position{0}, direction{0, 0, -1};
  glm::dvec3 color{1};
  double intensity = 1, range = 0;
  double innerConeAngle = 0, outerConeAngle = 0.7853981633974483;  // radians, as in glTF
};

struct ModelCamera {
  bool perspective = true;
  double yfov = 0.8, ymag = 1, znear = 0.01;
  std::optional<double> zfar;
  glm::dmat4 world{1.0};  // camera-to-world
};

struct Bounds {
  glm::dvec3 min{0}, max{0};
  glm::dvec3 center{0};
  double radius = 1;  // bounding sphere about center
};

// glTF's points and lines (modes 0-3, loops and strips as pairs of indices), kept apart from
// the triangles that everything else reads (the baker, the shadow and blended passes, the
// writer): the G-buffer pass alone draws them, as discs and lines a few pixels wide
// (shading.md "Points and lines"). A vertex without NORMAL has a zero normal: it faces the viewer.
// Their vertices are in world space, copied for each placement (Model::instances[0] draws them).
struct PointsAndLines {
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;
  std::vector<Primitive> points, lines;  // ranges of `indices`: one a point, two a segment
  bool empty() const { return points.empty() && lines.empty(); }
  template <class Visit>
  void forEachPrimitive(Visit visit) const {
    for (const Primitive& p : points) visit(p);
    for (const Primitive& p : lines) visit(p);
  }
};

// The pose a model is loaded in (scene.md "model.animation"): one of its animations, by index
// or by name (a name of digits that names none is read as an index), at `time` seconds on the
// file's keyframe clock, clamped to each channel's keyframes.
struct AnimationTime {
  std::variant<int, std::string> clip = 0;
  double time = 0;
  bool operator==(const AnimationTime&) const = default;
};

// What a cache of loaded models adds to a file's key for its pose: "" for the rest pose.
inline std::string poseKey(const std::optional<AnimationTime>& pose) {
  if (!pose) return "";
  const int* index = std::get_if<int>(&pose->clip);
  char time[32];
  std::snprintf(time, sizeof time, "%.17g", pose->time);
  return "\nanimation " + (index ? "#" + std::to_string(*index) : "'" + std::get<std::string>(pose->clip) + "'") + " at " + time;
}

// One of a model's animations, as `lucent validate` lists them: its name ("animation i" where
// the file gives none) and the span of its keyframes, seconds.
struct AnimationClip {
  std::string name;
  double start = 0, end = 0;
};

// The clips as the command line and errors list them: "0 'walk' (0-1.2 s), 1 'run' (0-0.8 s)".
inline std::string clipList(const std::vector<AnimationClip>& clips) {
  std::string list;
  for (size_t i = 0; i < clips.size(); ++i) {
    char span[64];
    std::snprintf(span, sizeof span, " (%.4g-%.4g s)", clips[i].start, clips[i].end);
    list += (i ? ", " : "") + std::to_string(i) + " '" + clips[i].name + "'" + span;
  }
  return list;
}

struct Model {
  std::vector<Vertex> vertices;        // in each geometry's frame: Primitive::firstInstance's instances place them
  std::vector<uint32_t> vertexSource;  // per vertex: its index in the glTF primitive's accessors
  std::vector<uint32_t> indices;
  std::vector<Primitive> primitives;
  std::vector<Instance> instances{Instance{}};  // the first is the identity (Instance)
  std::vector<Material> materials;
  std::vector<ModelTexture> textures;
  std::vector<ModelImage> images;
  std::vector<PunctualLight> lights;
  std::vector<ModelCamera> cameras;  // by glTF camera index, as placed by the first node using it
  // KHR_materials_variants: the variants' names (at most kMaxVariants), and for each material
  // the (variant, material) pairs of the variants that draw another in its place, by variant.
  // The mapping is the glTF's, per primitive; the loader makes it one a material by giving
  // primitives that share a material but not its mappings a copy of it (Material::copyOf).
  using VariantMapping = std::vector<std::pair<int, int>>;
  std::vector<std::string> variants;
  std::vector<VariantMapping> variantMaterials;  // by material; empty without variants
  std::vector<AnimationClip> animations;
  PointsAndLines pointsAndLines;
  Bounds bounds;
  // The triangles drawn: each primitive's, once for each of its instances.
  size_t triangleCount() const {
    size_t triangles = 0;
    for (const Primitive& p : primitives) triangles += size_t(p.indexCount / 3) * p.instanceCount;
    return triangles;
  }
  // Per material, whether a triangle draws it (every primitive kept has triangles).
  std::vector<bool> materialsWithTriangles() const {
    std::vector<bool> drawn(materials.size(), false);
    for (const Primitive& p : primitives) drawn[p.material] = true;
    return drawn;
  }
  // Per material, whether anything draws it: a triangle, a point or a line.
  std::vector<bool> drawnMaterials() const {
    std::vector<bool> drawn = materialsWithTriangles();
    pointsAndLines.forEachPrimitive([&](const Primitive& p) { drawn[p.material] = true; });
    return drawn;
  }
};

}  // namespace lucent
