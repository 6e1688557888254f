// glTF 2.0 -> Model: the parsed glTF (gltf_parse.h), each geometry once and placed by instances, each
// primitive charged to the model's budgets before its accessors are read (accessor_reader.h).
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <map>
#include <numbers>
#include <optional>

#include <set>
#include <tuple>
#include <unordered_map>

#include <tiny_gltf.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>

#include "core/checked_math.h"
#include "gltf/accessor_reader.h"
#include "gltf/animation_pose.h"
#include "gltf/gltf_loader.h"
#include "gltf/gltf_parse.h"
#include "gltf/morph_targets.h"
#include "gltf/skinning.h"
#include "gltf/specular_glossiness.h"
#include "gltf/vertex_attributes.h"
#include "image/png_encoder.h"
#include "image/texture_decode.h"
#include "model/drawn_positions.h"
#include "model/model.h"

namespace lucent {
namespace {

class Loader {
 public:
  Loader(const tinygltf::Model& gltf, const std::string& name, Warnings& warnings, const ModelLimits& limits, const Cancellation& cancel,
         const std::optional<AnimationTime>& animation)
      : g_(gltf), name_(name), warnings_(warnings), limits_(limits), cancel_(cancel), animation_(animation) {}

  std::shared_ptr<Model> load() {
    auto model = std::make_shared<Model>();
    m_ = model.get();
    readImagesAndTextures();
    readVariantNames();
    readMaterials();
    defaultMaterial_ = static_cast<int>(m_->materials.size());
    m_->animations = animationClips(g_);
    poses_.emplace(g_, accessors_, m_->animations, animation_, charge_, name_);
    m_->cameras.resize(g_.cameras.size());
    for (int root : sceneRoots()) visit(root, glm::dmat4(1.0), 0);
    for (const std::vector<PlacedPrimitive>& sharing : geometries_) addGeometry(sharing);
    if (usesDefaultMaterial_) m_->materials.push_back(Material{"default"});
    assignVariantMaterials();
    if (m_->indices.empty() && m_->pointsAndLines.empty())
      throw InputError(where("/meshes"), "the default scene has no triangles, lines or points to draw");
    updateBounds(*m_);
    return model;
  }

 private:
  std::string where(const std::string& pointer) const { return name_ + ": " + pointer; }

  // KHR_materials_variants' names, at the top level.
  void readVariantNames() {
    auto it = g_.extensions.find("KHR_materials_variants");
    if (it == g_.extensions.end() || !it->second.Has("variants")) return;
    const tinygltf::Value& variants = it->second.Get("variants");
    if (variants.ArrayLen() > kMaxVariants)
      throw InputError(where("/extensions/KHR_materials_variants/variants"),
                       std::to_string(variants.ArrayLen()) + " variants; at most " + std::to_string(kMaxVariants),
                       InputErrorKind::TooLarge);
    for (size_t i = 0; i < variants.ArrayLen(); ++i) {
      const tinygltf::Value& variant = variants.Get(static_cast<int>(i));
      const bool named = variant.IsObject() && variant.Has("name") && variant.Get("name").IsString();
      m_->variants.push_back(named ? variant.Get("name").Get<std::string>() : "variant " + std::to_string(i));
    }
  }

  // A primitive's KHR_materials_variants mappings: the (variant, material) pairs, by variant,
  // the last of a variant's winning; as large as the file's mappings, not the variants' count.
  Model::VariantMapping variantMapping(const tinygltf::Primitive& p, const std::string& at) const {
    std::map<int, int> byVariant;
    auto it = p.extensions.find("KHR_materials_variants");
    if (it == p.extensions.end() || !it->second.IsObject() || !it->second.Has("mappings")) return {};
    const tinygltf::Value& mappings = it->second.Get("mappings");
    for (int k = 0; k < static_cast<int>(mappings.ArrayLen()); ++k) {
      const std::string here = at + "/extensions/KHR_materials_variants/mappings/" + std::to_string(k);
      const tinygltf::Value& m = mappings.Get(k);
      const int material = m.IsObject() && m.Has("material") ? m.Get("material").GetNumberAsInt() : -1;
      if (material < 0 || material >= defaultMaterial_) throw InputError(where(here + "/material"), "material index out of range");
      const tinygltf::Value& variants = m.Get("variants");
      for (int v = 0; v < static_cast<int>(variants.ArrayLen()); ++v) {
        const int variant = variants.Get(v).GetNumberAsInt();
        if (variant < 0 || variant >= static_cast<int>(m_->variants.size()))
          throw InputError(where(here + "/variants/" + std::to_string(v)), "variant index out of range");
        byVariant[variant] = material;
      }
    }
    return {byVariant.begin(), byVariant.end()};
  }

  // Model::variantMaterials from the primitives' mappings (triangles', points' and lines'): a
  // material whose primitives map it differently gets a copy for each other mapping, its
  // primitives moved to it. Work is done once a glTF primitive, not once an instance of it (its
  // instances share one mapping).
  void assignVariantMaterials() {
    if (m_->variants.empty()) return;
    m_->variantMaterials.assign(m_->materials.size(), {});
    std::vector<bool> taken(m_->materials.size(), false);                 // a mapping is the material's own
    std::map<std::pair<int, const Model::VariantMapping*>, int> drawnAs;  // (material, mapping) -> the material drawn
    std::map<std::pair<int, Model::VariantMapping>, int> copies;          // (material, mapping) -> its copy
    const std::pair<std::vector<Primitive>*, const MappingList*> lists[] = {
        {&m_->primitives, &primitiveMappings_}, {&m_->pointsAndLines.points, &pointMappings_}, {&m_->pointsAndLines.lines, &lineMappings_}};
    for (const auto& [primitives, mappings] : lists)
      for (size_t k = 0; k < primitives->size(); ++k) {
        Primitive& p = (*primitives)[k];
        const Model::VariantMapping& mapping = *(*mappings)[k];
        auto [drawn, fresh] = drawnAs.try_emplace({p.material, &mapping}, p.material);
        if (fresh && !taken[p.material]) {
          taken[p.material] = true;
          m_->variantMaterials[p.material] = mapping;
        } else if (fresh && m_->variantMaterials[p.material] != mapping) {
          auto [copy, added] = copies.try_emplace({p.material, mapping}, static_cast<int>(m_->materials.size()));
          if (added) {
            Material m = m_->materials[p.material];
            m.copyOf = p.material;
            m_->materials.push_back(m);
            m_->variantMaterials.push_back(mapping);
          }
          drawn->second = copy->second;
        }
        p.material = drawn->second;
      }
  }

  void readImagesAndTextures() {
    for (size_t i = 0; i < g_.images.size(); ++i)
      m_->images.push_back({g_.images[i].uri.empty() ? "/images/" + std::to_string(i) : g_.images[i].uri, g_.images[i].image});
    for (size_t i = 0; i < g_.textures.size(); ++i) {
      const tinygltf::Texture& t = g_.textures[i];
      ModelTexture tex;
      if (t.source < -1 || t.source >= static_cast<int>(g_.images.size()))
        throw InputError(where("/textures/" + std::to_string(i) + "/source"), "image index out of range");
      tex.image = t.source;
      if (t.sampler >= static_cast<int>(g_.samplers.size()))
        throw InputError(where("/textures/" + std::to_string(i) + "/sampler"), "sampler index out of range");
      if (t.sampler >= 0) {
        const tinygltf::Sampler& s = g_.samplers[t.sampler];
        tex.sampler = {std::max(0, s.magFilter), std::max(0, s.minFilter), s.wrapS, s.wrapT};
      }
      m_->textures.push_back(tex);
    }
  }

  TextureRef textureRef(int index, int texCoord, const tinygltf::ExtensionMap& extensions, const std::string& at) const {
    TextureRef ref;
    if (index < 0) return ref;
    if (index >= static_cast<int>(m_->textures.size()) || m_->textures[index].image < 0) {
      warnings_.add(where(at) + ": texture " + std::to_string(index) + " is missing or has no image; ignored");
      return ref;
    }
    ref.texture = index;
    ref.texCoord = std::clamp(texCoord, 0, 1);
    auto it = extensions.find("KHR_texture_transform");
    if (it != extensions.end()) {
      const tinygltf::Value& x = it->second;
      glm::vec2 offset(0), scale(1);
      float rotation = 0;
      if (x.Has("offset")) offset = {x.Get("offset").Get(0).GetNumberAsDouble(), x.Get("offset").Get(1).GetNumberAsDouble()};
      if (x.Has("scale")) scale = {x.Get("scale").Get(0).GetNumberAsDouble(), x.Get("scale").Get(1).GetNumberAsDouble()};
      if (x.Has("rotation")) rotation = static_cast<float>(x.Get("rotation").GetNumberAsDouble());
      if (x.Has("texCoord")) ref.texCoord = std::clamp(x.Get("texCoord").GetNumberAsInt(), 0, 1);
      // KHR_texture_transform: T * R * S, R rotating UVs counter-clockwise (v points down).
      const float c = std::cos(rotation), s = std::sin(rotation);
      glm::mat3 t(1, 0, 0, 0, 1, 0, offset.x, offset.y, 1);
      glm::mat3 r(c, -s, 0, s, c, 0, 0, 0, 1);
      glm::mat3 sc(scale.x, 0, 0, 0, scale.y, 0, 0, 0, 1);
      ref.uvTransform = t * r * sc;
    }
    return ref;
  }
  TextureRef textureRef(const tinygltf::TextureInfo& info, const std::string& at) const {
    return textureRef(info.index, info.texCoord, info.extensions, at);
  }
  TextureRef textureRef(const tinygltf::Value& info, const std::string& at) const {
    if (!info.IsObject() || !info.Has("index")) return {};
    tinygltf::ExtensionMap ext;
    if (info.Has("extensions") && info.Get("extensions").Has("KHR_texture_transform"))
      ext["KHR_texture_transform"] = info.Get("extensions").Get("KHR_texture_transform");
    return textureRef(info.Get("index").GetNumberAsInt(), info.Has("texCoord") ? info.Get("texCoord").GetNumberAsInt() : 0, ext, at);
  }

  static double number(const tinygltf::Value& v, const char* key, double fallback) {
    return v.Has(key) && v.Get(key).IsNumber() ? v.Get(key).GetNumberAsDouble() : fallback;
  }

  // A material extension's factor, a file's value outside [lo, hi] drawn at the nearest bound.
  static float factor(const tinygltf::Value& v, const char* key, double fallback, double lo, double hi) {
    return static_cast<float>(std::clamp(number(v, key, fallback), lo, hi));
  }
  // Its colour factor likewise, channel by channel (gltf_properties checked it is three numbers).
  static glm::vec3 colorFactor(const tinygltf::Value& v, const char* key, glm::vec3 fallback, double lo, double hi) {
    if (!v.Has(key)) return fallback;
    glm::vec3 c;
    for (int i = 0; i < 3; ++i) c[i] = static_cast<float>(std::clamp(v.Get(key).Get(i).GetNumberAsDouble(), lo, hi));
    return c;
  }

  // Material extensions the renderer draws; any other on a material is drawn without, and said.
  static bool drawsMaterialExtension(const std::string& name) {
    return name == "KHR_materials_emissive_strength" || name == "KHR_materials_volume" || name == "LUCENT_materials_translucency" ||
           name == "KHR_materials_unlit" || name == "KHR_materials_pbrSpecularGlossiness" || name == "KHR_materials_transmission" ||
           name == "KHR_materials_ior" || name == "KHR_materials_specular" || name == "KHR_materials_clearcoat" ||
           name == "KHR_materials_sheen" || name == "KHR_materials_iridescence" || name == "KHR_materials_anisotropy";
  }

  // One warning an extension the renderer ignores, naming every material that has it (the
  // first few by name): a model of 98 materials with sheen is one line, not 98.
  void warnIgnoredMaterialExtensions() {
    std::map<std::string, std::vector<std::string>> materialsOf;
    for (size_t i = 0; i < g_.materials.size(); ++i)
      for (const auto& [name, value] : g_.materials[i].extensions)
        if (!drawsMaterialExtension(name)) materialsOf[name].push_back("'" + g_.materials[i].name + "' (" + std::to_string(i) + ")");
    constexpr size_t kNamed = 4;
    for (const auto& [extension, materials] : materialsOf) {
      std::string named;
      for (size_t k = 0; k < std::min(kNamed, materials.size()); ++k) named += (k ? ", " : "") + materials[k];
      if (materials.size() > kNamed) named += " and " + std::to_string(materials.size() - kNamed) + " more";
      warnings_.add(where("/materials") + ": " + extension + " is not drawn; the material" + (materials.size() > 1 ? "s " : " ") + named +
                    (materials.size() > 1 ? " are" : " is") + " drawn without it");
    }
  }

  // KHR_materials_pbrSpecularGlossiness as metallic-roughness (specular_glossiness.h): its
  // factors alone, or its textures texel by texel into two images added to the model, placed
  // (texCoord, transform, sampler) as its diffuse texture, else its specular-glossiness one.
  void convertSpecularGlossiness(Material& m, const tinygltf::Value& v, const std::string& at) {
    SpecularGlossiness sg;
    if (v.Has("diffuseFactor"))
      for (int c = 0; c < 4; ++c) sg.diffuse[c] = static_cast<float>(v.Get("diffuseFactor").Get(c).GetNumberAsDouble());
    if (v.Has("specularFactor"))
      for (int c = 0; c < 3; ++c) sg.specular[c] = static_cast<float>(v.Get("specularFactor").Get(c).GetNumberAsDouble());
    sg.glossiness = static_cast<float>(number(v, "glossinessFactor", 1));
    const TextureRef diffuse = textureRef(v.Get("diffuseTexture"), at + "/extensions/KHR_materials_pbrSpecularGlossiness");
    const TextureRef specular = textureRef(v.Get("specularGlossinessTexture"), at + "/extensions/KHR_materials_pbrSpecularGlossiness");
    m.metallicRoughness = {};
    if (!diffuse && !specular) {
      const MetallicRoughness mr = toMetallicRoughness(sg);
      m.baseColorFactor = mr.baseColor;
      m.metallicFactor = mr.metallic;
      m.roughnessFactor = mr.roughness;
      return;
    }
    // Materials that share their textures and factors share one conversion.
    const std::vector<float> key = {float(diffuse.texture), float(specular.texture), sg.diffuse.r,  sg.diffuse.g,  sg.diffuse.b,
                                    sg.diffuse.a,           sg.specular.r,           sg.specular.g, sg.specular.b, sg.glossiness};
    auto& converted = convertedTextures_[key];
    if (converted.first.texture < 0) {
      const TextureRef& placed = diffuse ? diffuse : specular;
      chargeConversion(placed, at + "/extensions/KHR_materials_pbrSpecularGlossiness");
      const DecodedImage d = diffuse ? decodedTexture(diffuse) : DecodedImage{};
      const DecodedImage s = specular ? decodedTexture(specular) : DecodedImage{};
      const ConvertedTextures t = toMetallicRoughnessTextures(diffuse ? &d : nullptr, specular ? &s : nullptr, sg, cancel_);
      converted = {addedTexture(t.baseColor, placed, at + " base colour (from specular-glossiness)"),
                   addedTexture(t.metallicRoughness, placed, at + " metallic-roughness (from specular-glossiness)")};
    }
    m.baseColor = converted.first;
    m.metallicRoughness = converted.second;
    m.baseColorFactor = glm::vec4(1);
    m.metallicFactor = m.roughnessFactor = 1;
  }
  // Decoded for a conversion, within one budget for the whole model: the renderer's for all
  // the textures of a render, so a model cannot make the loader decode more than a render of it
  // would.
  DecodedImage decodedTexture(const TextureRef& ref) {
    cancel_.check();
    const ModelImage& image = m_->images[m_->textures[ref.texture].image];
    return decodeImage(image.encoded, image.name, limits_.textures, conversionBudget_);
  }
  // What a conversion at the size of `placed` allocates besides its inputs (charged as they are
  // decoded), charged to the same budget from the image's header, before any of it is: the two
  // RGBA8 outputs and the float copy each is encoded from (PngPixels), one at a time. An 11000^2
  // texture took 4.3 GB and over a minute outside every budget.
  void chargeConversion(const TextureRef& placed, const std::string& at) {
    const ModelImage& image = m_->images[m_->textures[placed.texture].image];
    const auto [width, height] = imageDimensions(image.encoded, image.name);
    const uint64_t bytes = uint64_t(width) * uint64_t(height) * (2 * 4 + 4 * sizeof(float));
    if (bytes > conversionBudget_)
      throw InputError(where(at),
                       "converting a " + std::to_string(width) + "x" + std::to_string(height) +
                           " specular-glossiness texture would exceed the decoded texture limit of " +
                           std::to_string(limits_.textures.maxDecodedBytes) + " bytes",
                       InputErrorKind::TooLarge);
    conversionBudget_ -= bytes;
  }
  TextureRef addedTexture(const DecodedImage& pixels, const TextureRef& placed, const std::string& name) {
    std::vector<float> unit(pixels.rgba.size());
    std::transform(pixels.rgba.begin(), pixels.rgba.end(), unit.begin(), [](uint8_t v) { return v / 255.0f; });
    m_->images.push_back({name, encodePng({unit.data(), pixels.width, pixels.height, 4, 8, false})});
    m_->textures.push_back({static_cast<int>(m_->images.size()) - 1, m_->textures[placed.texture].sampler});
    TextureRef ref = placed;
    ref.texture = static_cast<int>(m_->textures.size()) - 1;
    return ref;
  }

  // KHR_materials_ior and KHR_materials_specular (shading.md F1-F2). An ior below 0 is read as
  // 0 (f0 = 1; the extension allows 0 and values from 1), a negative colour as 0: F1 stays finite.
  void readSpecular(Material& m, const tinygltf::ExtensionMap& extensions, const std::string& at) const {
    if (auto it = extensions.find("KHR_materials_ior"); it != extensions.end())
      m.ior = static_cast<float>(std::max(number(it->second, "ior", 1.5), 0.0));
    auto it = extensions.find("KHR_materials_specular");
    if (it == extensions.end()) return;
    const tinygltf::Value& v = it->second;
    const std::string ext = at + "/extensions/KHR_materials_specular";
    m.specularFactor = factor(v, "specularFactor", 1, 0, 1);
    m.specularColorFactor = colorFactor(v, "specularColorFactor", m.specularColorFactor, 0, HUGE_VAL);
    m.specularTexture = textureRef(v.Get("specularTexture"), ext);
    m.specularColorTexture = textureRef(v.Get("specularColorTexture"), ext);
  }

  // KHR_materials_clearcoat (shading.md C0).
  void readClearcoat(Material& m, const tinygltf::ExtensionMap& extensions, const std::string& at) const {
    auto it = extensions.find("KHR_materials_clearcoat");
    if (it == extensions.end()) return;
    const tinygltf::Value& v = it->second;
    const std::string ext = at + "/extensions/KHR_materials_clearcoat";
    m.clearcoatFactor = factor(v, "clearcoatFactor", 0, 0, 1);
    m.clearcoatRoughnessFactor = factor(v, "clearcoatRoughnessFactor", 0, 0, 1);
    m.clearcoatTexture = textureRef(v.Get("clearcoatTexture"), ext);
    m.clearcoatRoughnessTexture = textureRef(v.Get("clearcoatRoughnessTexture"), ext);
    m.clearcoatNormalTexture = textureRef(v.Get("clearcoatNormalTexture"), ext);
    if (m.clearcoatNormalTexture) m.clearcoatNormalScale = static_cast<float>(number(v.Get("clearcoatNormalTexture"), "scale", 1));
  }

  // KHR_materials_sheen (shading.md H0).
  void readSheen(Material& m, const tinygltf::ExtensionMap& extensions, const std::string& at) const {
    auto it = extensions.find("KHR_materials_sheen");
    if (it == extensions.end()) return;
    const tinygltf::Value& v = it->second;
    const std::string ext = at + "/extensions/KHR_materials_sheen";
    m.sheenColorFactor = colorFactor(v, "sheenColorFactor", m.sheenColorFactor, 0, 1);
    m.sheenRoughnessFactor = factor(v, "sheenRoughnessFactor", 0, 0, 1);
    m.sheenColorTexture = textureRef(v.Get("sheenColorTexture"), ext);
    m.sheenRoughnessTexture = textureRef(v.Get("sheenRoughnessTexture"), ext);
  }

  // KHR_materials_iridescence (shading.md K0): its schema's ranges, a file's values outside
  // drawn at the nearest bound.
  void readIridescence(Material& m, const tinygltf::ExtensionMap& extensions, const std::string& at) const {
    auto it = extensions.find("KHR_materials_iridescence");
    if (it == extensions.end()) return;
    const tinygltf::Value& v = it->second;
    const std::string ext = at + "/extensions/KHR_materials_iridescence";
    m.iridescenceFactor = factor(v, "iridescenceFactor", 0, 0, 1);
    m.iridescenceIor = factor(v, "iridescenceIor", 1.3, 1, 1000);
    m.iridescenceThicknessMinimum = factor(v, "iridescenceThicknessMinimum", 100, 0, 1e5);
    m.iridescenceThicknessMaximum = factor(v, "iridescenceThicknessMaximum", 400, 0, 1e5);
    m.iridescenceTexture = textureRef(v.Get("iridescenceTexture"), ext);
    m.iridescenceThicknessTexture = textureRef(v.Get("iridescenceThicknessTexture"), ext);
  }

  // KHR_materials_anisotropy (shading.md N0): the strength in [0, 1], the rotation any angle
  // (reduced to one turn in double, so that a large one keeps its direction in float).
  void readAnisotropy(Material& m, const tinygltf::ExtensionMap& extensions, const std::string& at) const {
    auto it = extensions.find("KHR_materials_anisotropy");
    if (it == extensions.end()) return;
    const tinygltf::Value& v = it->second;
    m.anisotropyStrength = factor(v, "anisotropyStrength", 0, 0, 1);
    m.anisotropyRotation = static_cast<float>(std::remainder(number(v, "anisotropyRotation", 0), 2 * std::numbers::pi));
    m.anisotropyTexture = textureRef(v.Get("anisotropyTexture"), at + "/extensions/KHR_materials_anisotropy");
  }

  void readMaterials() {
    warnIgnoredMaterialExtensions();
    for (size_t i = 0; i < g_.materials.size(); ++i) {
      const tinygltf::Material& gm = g_.materials[i];
      const std::string at = "/materials/" + std::to_string(i);
      const auto& pbr = gm.pbrMetallicRoughness;
      Material m;
      m.name = gm.name;
      // glTF 2.0 section 5.22: these factors are in [0, 1]; a file's 1.0000001 is drawn as 1.
      if (pbr.baseColorFactor.size() == 4)
        m.baseColorFactor = glm::clamp(
            glm::dvec4(pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2], pbr.baseColorFactor[3]), 0.0, 1.0);
      m.metallicFactor = static_cast<float>(std::clamp(pbr.metallicFactor, 0.0, 1.0));
      m.roughnessFactor = static_cast<float>(std::clamp(pbr.roughnessFactor, 0.0, 1.0));
      if (gm.emissiveFactor.size() == 3)
        m.emissiveFactor = glm::clamp(glm::dvec3(gm.emissiveFactor[0], gm.emissiveFactor[1], gm.emissiveFactor[2]), 0.0, 1.0);
      m.baseColor = textureRef(pbr.baseColorTexture, at);
      m.metallicRoughness = textureRef(pbr.metallicRoughnessTexture, at);
      m.normal = textureRef(gm.normalTexture.index, gm.normalTexture.texCoord, gm.normalTexture.extensions, at);
      m.normalScale = static_cast<float>(gm.normalTexture.scale);
      m.occlusion = textureRef(gm.occlusionTexture.index, gm.occlusionTexture.texCoord, gm.occlusionTexture.extensions, at);
      m.occlusionStrength = static_cast<float>(gm.occlusionTexture.strength);
      m.emissive = textureRef(gm.emissiveTexture, at);
      m.alphaMode = gm.alphaMode == "MASK" ? AlphaMode::Mask : gm.alphaMode == "BLEND" ? AlphaMode::Blend : AlphaMode::Opaque;
      m.alphaCutoff = static_cast<float>(gm.alphaCutoff);
      if (auto it = gm.extensions.find("KHR_materials_transmission"); it != gm.extensions.end()) {
        m.transmission = std::clamp(static_cast<float>(number(it->second, "transmissionFactor", 0)), 0.0f, 1.0f);
        m.transmissionTexture = textureRef(it->second.Get("transmissionTexture"), at + "/extensions/KHR_materials_transmission");
      }
      readSpecular(m, gm.extensions, at);
      readClearcoat(m, gm.extensions, at);
      readSheen(m, gm.extensions, at);
      readIridescence(m, gm.extensions, at);
      readAnisotropy(m, gm.extensions, at);
      if (auto it = gm.extensions.find("KHR_materials_pbrSpecularGlossiness"); it != gm.extensions.end())
        convertSpecularGlossiness(m, it->second, at);
      m.doubleSided = gm.doubleSided;
      m.unlit = gm.extensions.count("KHR_materials_unlit") > 0;
      if (auto it = gm.extensions.find("KHR_materials_emissive_strength"); it != gm.extensions.end())
        m.emissiveStrength = static_cast<float>(number(it->second, "emissiveStrength", 1));
      if (auto it = gm.extensions.find("KHR_materials_volume"); it != gm.extensions.end()) {
        const tinygltf::Value& v = it->second;
        VolumeThickness vol;
        vol.thicknessFactor = static_cast<float>(number(v, "thicknessFactor", 0));
        if (v.Has("thicknessTexture")) vol.thicknessTexture = textureRef(v.Get("thicknessTexture"), at);
        vol.attenuationDistance = static_cast<float>(number(v, "attenuationDistance", 0));
        if (v.Has("attenuationColor"))
          for (int c = 0; c < 3; ++c) vol.attenuationColor[c] = static_cast<float>(v.Get("attenuationColor").Get(c).GetNumberAsDouble());
        m.volume = vol;
      }
      if (auto it = gm.extensions.find("LUCENT_materials_translucency"); it != gm.extensions.end()) {
        const tinygltf::Value& v = it->second;
        MaterialTranslucency t;
        t.power = static_cast<float>(number(v, "power", t.power));
        t.distortion = static_cast<float>(number(v, "distortion", t.distortion));
        t.ambient = static_cast<float>(number(v, "ambient", t.ambient));
        t.scale = static_cast<float>(number(v, "scale", t.scale));
        if (v.Has("tint"))
          for (int c = 0; c < 3; ++c) t.tint[c] = static_cast<float>(v.Get("tint").Get(c).GetNumberAsDouble());
        if (v.Has("thicknessTexture")) t.thicknessTexture = textureRef(v.Get("thicknessTexture"), at);
        m.translucency = t;
      }
      m_->materials.push_back(m);
    }
  }

  std::vector<int> sceneRoots() const {
    if (!g_.scenes.empty()) {
      int s = g_.defaultScene >= 0 && g_.defaultScene < static_cast<int>(g_.scenes.size()) ? g_.defaultScene : 0;
      return g_.scenes[s].nodes;
    }
    std::vector<bool> isChild(g_.nodes.size());
    for (const auto& n : g_.nodes)
      for (int c : n.children)
        if (c >= 0 && c < static_cast<int>(isChild.size())) isChild[c] = true;
    std::vector<int> roots;
    for (size_t i = 0; i < g_.nodes.size(); ++i)
      if (!isChild[i]) roots.push_back(static_cast<int>(i));
    return roots;
  }

  void visit(int nodeIndex, const glm::dmat4& parent, int depth) {
    if (nodeIndex < 0 || nodeIndex >= static_cast<int>(g_.nodes.size()))
      throw InputError(where("/nodes"), "node index " + std::to_string(nodeIndex) + " out of range");
    if (depth > 256) throw InputError(where("/nodes/" + std::to_string(nodeIndex)), "node hierarchy deeper than 256 levels (a cycle?)");
    // Depth alone does not bound the work: 41 nodes that each name the next twice are 2^40 paths.
    chargeNodeInstances(1, "/nodes/" + std::to_string(nodeIndex) + "/children");
    cancel_.check();
    const tinygltf::Node& node = g_.nodes[nodeIndex];
    const glm::dmat4 world = parent * poses_->local(nodeIndex);
    if (node.mesh >= 0) addMesh(nodeIndex, world);
    if (node.camera >= 0 && node.camera < static_cast<int>(g_.cameras.size())) addCamera(node.camera, world);
    if (auto it = node.extensions.find("KHR_lights_punctual"); it != node.extensions.end() && it->second.Has("light"))
      addLight(it->second.Get("light").GetNumberAsInt(), world);
    for (int child : node.children) visit(child, world, depth + 1);
  }

  void addCamera(int index, const glm::dmat4& world) {
    const tinygltf::Camera& c = g_.cameras[index];
    ModelCamera& cam = m_->cameras[index];
    cam.world = world;
    cam.perspective = c.type != "orthographic";
    if (cam.perspective) {
      cam.yfov = c.perspective.yfov;
      cam.znear = c.perspective.znear;
      if (c.perspective.zfar > 0) cam.zfar = c.perspective.zfar;
    } else {
      cam.ymag = c.orthographic.ymag;
      cam.znear = c.orthographic.znear;
      cam.zfar = c.orthographic.zfar;
    }
  }

  void addLight(int index, const glm::dmat4& world) {
    auto ext = g_.extensions.find("KHR_lights_punctual");
    if (ext == g_.extensions.end() || !ext->second.Has("lights")) return;
    const tinygltf::Value& lights = ext->second.Get("lights");
    if (index < 0 || index >= static_cast<int>(lights.ArrayLen())) {
      warnings_.add(where("/extensions/KHR_lights_punctual") + ": light " + std::to_string(index) + " out of range; ignored");
      return;
    }
    const tinygltf::Value& l = lights.Get(index);
    PunctualLight light;
    const std::string type = l.Has("type") ? l.Get("type").Get<std::string>() : "point";
    light.type = type == "directional" ? PunctualLight::Type::Directional
                 : type == "spot"      ? PunctualLight::Type::Spot
                                       : PunctualLight::Type::Point;
    if (l.Has("color"))
      for (int c = 0; c < 3; ++c) light.color[c] = l.Get("color").Get(c).GetNumberAsDouble();
    light.intensity = number(l, "intensity", 1);
    light.range = number(l, "range", 0);
    if (l.Has("spot")) {
      light.innerConeAngle = number(l.Get("spot"), "innerConeAngle", 0);
      light.outerConeAngle = number(l.Get("spot"), "outerConeAngle", light.outerConeAngle);
    }
    light.position = glm::dvec3(world[3]);
    light.direction = glm::dvec3(world * glm::dvec4(0, 0, -1, 0));
    m_->lights.push_back(light);
  }

  int attribute(const tinygltf::Primitive& p, const char* name) const {
    auto it = p.attributes.find(name);
    return it == p.attributes.end() ? -1 : it->second;
  }

  // `count` more node instances placed (each a draw of the node's mesh), against their limit:
  // depth alone does not bound the work, as 41 nodes that each name the next twice are 2^40
  // paths, and one instancing accessor can declare 10^9 instances.
  void chargeNodeInstances(uint64_t count, const std::string& at) {
    if (count > limits_.maxNodeInstances || (nodeInstances_ += count) > limits_.maxNodeInstances)
      throw InputError(where(at),
                       "the default scene places more than " + std::to_string(limits_.maxNodeInstances) +
                           " node instances (nodes reached through many parents, or instanced)",
                       InputErrorKind::TooLarge);
  }

  // Where a node draws its mesh in the node's frame: once, or, with EXT_mesh_gpu_instancing,
  // at each instance's T x R x S.
  std::vector<glm::dmat4> meshPlacements(const tinygltf::Node& node, const std::string& at) {
    const auto it = node.extensions.find("EXT_mesh_gpu_instancing");
    if (it == node.extensions.end()) return {glm::dmat4(1.0)};
    return instanceMatrices(it->second, at + "/extensions/EXT_mesh_gpu_instancing");
  }

  // EXT_mesh_gpu_instancing: each instance's T x R x S, from the attributes given (TRANSLATION
  // and SCALE VEC3, ROTATION VEC4, floats or normalised integers; every one's count the same;
  // absent: identity), charged as node instances before an accessor is read.
  std::vector<glm::dmat4> instanceMatrices(const tinygltf::Value& extension, const std::string& at) {
    const tinygltf::Value& attributes = extension.Get("attributes");
    if (!attributes.IsObject()) throw InputError(where(at + "/attributes"), "must be an object naming the instances' accessors");
    struct Channel {
      const char* name;
      int type;
      std::vector<float> values;
    } channels[3] = {{"TRANSLATION", TINYGLTF_TYPE_VEC3, {}}, {"ROTATION", TINYGLTF_TYPE_VEC4, {}}, {"SCALE", TINYGLTF_TYPE_VEC3, {}}};
    std::optional<uint64_t> count;
    for (Channel& c : channels) {
      if (!attributes.Has(c.name)) continue;
      const std::string pointer = at + "/attributes/" + c.name;
      const tinygltf::Value& index = attributes.Get(c.name);
      if (!index.IsInt()) throw InputError(where(pointer), "must be an accessor index");
      const tinygltf::Accessor& a = accessors_.accessor(index.GetNumberAsInt(), pointer);
      if (a.type != c.type)
        throw InputError(where(pointer), std::string("must be a ") + (c.type == TINYGLTF_TYPE_VEC3 ? "VEC3" : "VEC4") + " accessor");
      if (count && *count != a.count) throw InputError(where(pointer), "count differs from the other instancing attributes'");
      if (!count) chargeNodeInstances(a.count, pointer);
      count = a.count;
      c.values = accessors_.readFloats(index.GetNumberAsInt(), c.type == TINYGLTF_TYPE_VEC3 ? 3 : 4, pointer);
    }
    if (!count) throw InputError(where(at + "/attributes"), "names none of TRANSLATION, ROTATION and SCALE");
    // Instance i's element of a channel, or the identity's where the channel is absent.
    auto element = [](const Channel& c, size_t i, glm::dvec4 identity) {
      const int n = c.type == TINYGLTF_TYPE_VEC3 ? 3 : 4;
      if (c.values.empty()) return identity;
      for (int k = 0; k < n; ++k) identity[k] = c.values[n * i + k];
      return identity;
    };
    std::vector<glm::dmat4> matrices(*count);
    for (size_t i = 0; i < matrices.size(); ++i) {
      const glm::dvec4 r = element(channels[1], i, glm::dvec4(0, 0, 0, 1));
      matrices[i] = NodeTransform{glm::dvec3(element(channels[0], i, glm::dvec4(0))), glm::dquat(r.w, r.x, r.y, r.z),
                                  glm::dvec3(element(channels[2], i, glm::dvec4(1)))}
                        .matrix();
    }
    return matrices;
  }

  // How a node poses its mesh: the morph weights (NodePoses::weights) and, where the node has
  // a skin, the skin's joint matrices.
  struct MeshPose {
    std::vector<double> weights;
    int skin = -1;  // the node's; -1 for none
    const std::vector<glm::dmat4>* joints = nullptr;
    // Whether primitive `p` is moved by the joints: skinned, and with joints to be moved by.
    bool skins(const tinygltf::Primitive& p) const {
      return skin >= 0 && p.attributes.count(kSkinAttributes[0]) && p.attributes.count(kSkinAttributes[1]);
    }
  };

  // A node's transform as the vertices need it: positions by `world`, normals by its inverse
  // transpose, and the winding reversed where it mirrors.
  struct Placement {
    glm::dmat4 world;
    glm::dmat3 normalMatrix;
    bool flipWinding;
  };
  static Placement placementAt(const glm::dmat4& world) {
    return {world, glm::transpose(glm::inverse(glm::dmat3(world))), glm::determinant(glm::dmat3(world)) < 0};
  }

  // A glTF primitive's geometry as the loader builds it: the accessors its vertices and
  // elements are read from, the pose that moves them (the weights, as bits, and the skin whose
  // joints move it, -1 for none), and the UV set its tangents follow where it has none (its
  // material's choice). Primitives of one key (a mesh that several nodes place; meshes that name
  // the same accessors) are read and stored once.
  using GeometryKey =
      std::tuple<std::map<std::string, int>, int, int, std::vector<std::map<std::string, int>>, std::vector<uint64_t>, int, int>;
  GeometryKey geometryKey(const tinygltf::Primitive& p, const MeshPose& pose) const {
    std::vector<uint64_t> weights;
    for (double w : pose.weights) weights.push_back(std::bit_cast<uint64_t>(w));
    return {p.attributes, p.indices, p.mode, p.targets, weights, pose.skins(p) ? pose.skin : -1, tangentUvSet(p)};
  }

  // How one node draws its mesh: the pose, and where: at the node's placements, or, for a
  // skinned primitive, at its instances alone. Held once a node, however many primitives.
  struct NodeDraw {
    MeshPose pose;
    std::vector<Placement> placed, skinnedPlaced;
  };
  // A glTF primitive as a node places it: its mesh and index, and the node's draw of it.
  struct PlacedPrimitive {
    int mesh, primitive;
    std::shared_ptr<const NodeDraw> node;
    bool skinned;  // placed at skinnedPlaced
    const MeshPose& pose() const { return node->pose; }
    const std::vector<Placement>& placements() const { return skinned ? node->skinnedPlaced : node->placed; }
  };

  // Node `nodeIndex`'s mesh, placed at `world` (at each EXT_mesh_gpu_instancing instance in
  // it) and posed: morphed by the node's weights; its skinned primitives moved by their joints
  // instead (glTF 2.0 section 3.7.3: a skinned mesh's node transform is ignored), placed at the
  // instances alone. Its triangles join their geometry's placements (addGeometry builds them
  // once the scene is traversed); its points and lines are built here.
  void addMesh(int nodeIndex, const glm::dmat4& world) {
    const tinygltf::Node& node = g_.nodes[nodeIndex];
    const std::string nodeAt = "/nodes/" + std::to_string(nodeIndex);
    if (node.mesh >= static_cast<int>(g_.meshes.size())) throw InputError(where(nodeAt + "/mesh"), "mesh index out of range");
    const tinygltf::Mesh& mesh = g_.meshes[node.mesh];
    // The weights, one a target, charged as each node instance holds them: a mesh's million
    // targets placed by many nodes are refused before they are looped over.
    chargeBytes(checkedMul(mesh.primitives.empty() ? 0 : mesh.primitives[0].targets.size(), sizeof(double)), nodeAt + "/weights");
    auto draw = std::make_shared<NodeDraw>();
    MeshPose& pose = draw->pose;
    pose.weights = poses_->weights(nodeIndex, mesh);
    pose.skin = node.skin;
    if (std::any_of(mesh.primitives.begin(), mesh.primitives.end(), [&](const tinygltf::Primitive& p) { return pose.skins(p); }))
      pose.joints = &jointsOf(node.skin);
    const std::vector<glm::dmat4> instances = meshPlacements(node, nodeAt);
    chargeBytes(checkedMul(instances.size(), 2 * sizeof(Placement)), nodeAt);
    for (const glm::dmat4& instance : instances) {
      draw->placed.push_back(placementAt(world * instance));
      if (pose.skin >= 0) draw->skinnedPlaced.push_back(placementAt(instance));
    }
    for (size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
      const tinygltf::Primitive& p = mesh.primitives[pi];
      const std::string at = "/meshes/" + std::to_string(node.mesh) + "/primitives/" + std::to_string(pi);
      const int positionAccessor = attribute(p, "POSITION");
      if (positionAccessor < 0) {
        warnings_.add(where(at) + ": no POSITION attribute; primitive skipped");
        continue;
      }
      const PlacedPrimitive placed{node.mesh, static_cast<int>(pi), draw, pose.skins(p)};
      if (p.mode < TINYGLTF_MODE_TRIANGLES) {  // 4-6 are triangles; gltf_properties refuses a mode outside 0-6
        addPointsOrLines(p, at, positionAccessor, placed);
        continue;
      }
      // Charged as it is placed, before the scene is traversed to its end.
      chargeElements(p, at, positionAccessor, placed.placements().size());
      chargeBytes(sizeof(PlacedPrimitive), at);
      const auto [it, fresh] = geometryIndex_.try_emplace(geometryKey(p, pose), geometries_.size());
      if (fresh) geometries_.emplace_back();
      geometries_[it->second].push_back(placed);
    }
  }

  // Skin `skin`'s joint matrices, computed once a skin (they do not depend on the node that
  // draws it).
  const std::vector<glm::dmat4>& jointsOf(int skin) {
    auto it = jointsOfSkin_.find(skin);
    if (it == jointsOfSkin_.end())
      it = jointsOfSkin_
               .emplace(skin, jointMatrices(
                                  g_, skin, accessors_, [this](int n) { return worldOf(n); }, charge_, name_))
               .first;
    return it->second;
  }

  // Node `n`'s world transform in the pose, through its first parent (a joint has one place),
  // each node's computed once.
  glm::dmat4 worldOf(int n) {
    if (worlds_.empty()) {
      worlds_.resize(g_.nodes.size());
      parents_.assign(g_.nodes.size(), -1);
      for (size_t i = 0; i < g_.nodes.size(); ++i)
        for (int c : g_.nodes[i].children)
          if (c >= 0 && c < static_cast<int>(g_.nodes.size()) && parents_[c] < 0) parents_[c] = static_cast<int>(i);
    }
    std::vector<int> chain;  // n and its ancestors up to the first whose transform is known
    for (int k = n; k >= 0 && !worlds_[k]; k = parents_[k]) {
      if (chain.size() > 256) throw InputError(where("/nodes/" + std::to_string(n)), "node hierarchy deeper than 256 levels (a cycle?)");
      chain.push_back(k);
    }
    for (auto k = chain.rbegin(); k != chain.rend(); ++k) {
      const int parent = parents_[*k];
      worlds_[*k] = (parent >= 0 ? *worlds_[parent] : glm::dmat4(1.0)) * poses_->local(*k);
    }
    return *worlds_[n];
  }

  // Bytes the model's geometry will take, charged against its budget before they are allocated.
  void chargeBytes(std::optional<uint64_t> bytes, const std::string& at) {
    if (!bytes) throw InputError(where(at), "the element count overflows 64 bits", InputErrorKind::TooLarge);
    decodedBytes_ += *bytes;  // no wrap: each charge is below 2^64 and the sum stops at the budget
    if (*bytes > limits_.maxDecodedBytes || decodedBytes_ > limits_.maxDecodedBytes)
      throw InputError(where(at),
                       "decoding the model's geometry would take more than " + std::to_string(limits_.maxDecodedBytes >> 20) + " MiB",
                       InputErrorKind::TooLarge);
  }

  // A primitive's elements (triangles, points or segments: each counts as a triangle), from its
  // accessors' counts alone, charged against the triangle limit once for each of the
  // `placements` drawn before a byte of it is read. A 460-byte file can declare
  // 10^8-element accessors.
  void chargeElements(const tinygltf::Primitive& p, const std::string& at, int positionAccessor, uint64_t placements) {
    const std::optional<uint64_t> placed = checkedMul(elementCount(p.mode, indexCount(p, at, positionAccessor)), placements);
    if (!placed || *placed > limits_.maxTriangles || elementsPlaced_ + *placed > limits_.maxTriangles)
      throw InputError(where(at), "the model has more than " + std::to_string(limits_.maxTriangles) + " triangles",
                       InputErrorKind::TooLarge);
    elementsPlaced_ += *placed;
  }

  // The indices a primitive reads: its indices accessor's count, else its vertices'.
  uint64_t indexCount(const tinygltf::Primitive& p, const std::string& at, int positionAccessor) const {
    return p.indices >= 0 ? accessors_.accessor(p.indices, at + "/indices").count
                          : accessors_.accessor(positionAccessor, at + "/attributes/POSITION").count;
  }

  // The bytes a primitive decodes (each attribute as up to four floats, its indices read and
  // triangulated, the vertices built) and what posing it reads (the targets its weights move,
  // a skinned primitive's joints and weights), from its accessors' counts alone, charged
  // against the model's budget before a byte of it is read, once for each of the `copies`
  // stored (one for a geometry drawn instanced).
  void chargeDecoding(const tinygltf::Primitive& p, const std::string& at, int positionAccessor, uint64_t copies, const MeshPose& pose) {
    uint64_t bytes = 0;
    auto add = [&](std::optional<uint64_t> b, const std::string& what) {
      const std::optional<uint64_t> total = b ? checkedAdd(bytes, *b) : std::nullopt;
      if (!total) throw InputError(where(what), "the element count overflows 64 bits", InputErrorKind::TooLarge);
      bytes = *total;
    };
    auto addAttributes = [&](const auto& names) {
      for (const char* name : names)
        if (const int index = attribute(p, name); index >= 0)
          add(checkedMul(accessors_.accessor(index, at + "/attributes/" + name).count, 4 * sizeof(float)),
              "/accessors/" + std::to_string(index) + "/count");
    };
    addAttributes(kDecodedAttributes);
    if (pose.skins(p)) addAttributes(kSkinAttributes);
    for (size_t k = 0; k < p.targets.size(); ++k)
      for (const MorphedAttribute& morphed : kMorphedAttributes)
        if (const auto it = targetMoves(pose.weights, k) ? p.targets[k].find(morphed.name) : p.targets[k].end(); it != p.targets[k].end())
          add(checkedMul(accessors_.accessor(it->second, at + "/targets/" + std::to_string(k) + "/" + morphed.name).count,
                         3 * sizeof(float)),
              "/accessors/" + std::to_string(it->second) + "/count");
    const uint64_t vertexCount = accessors_.accessor(positionAccessor, at + "/attributes/POSITION").count;
    const uint64_t indices = indexCount(p, at, positionAccessor);
    if (p.indices >= 0) add(checkedMul(indices, 2 * sizeof(uint32_t)), "/accessors/" + std::to_string(p.indices) + "/count");
    const uint64_t triangles = elementCount(p.mode, indices);
    add(checkedMul(triangles, 6 * sizeof(uint32_t)), at);
    // The vertices built: three a triangle where flat-shaded (no NORMAL), else the accessors'
    // every one (points and lines copy them all, used or not).
    const bool flatShaded = p.mode >= TINYGLTF_MODE_TRIANGLES && attribute(p, "NORMAL") < 0;
    add(checkedMul(flatShaded ? 3 * triangles : vertexCount, sizeof(Vertex) + sizeof(uint32_t)), at);
    chargeBytes(checkedMul(bytes, copies), at);
  }

  // A geometry's triangles, read once for every glTF primitive that shares it (`sharing`, each
  // with its node's placements). Placed once, its vertices are placed by the loader and drawn
  // at the identity instance; placed more often, they stay in the geometry's frame, and each
  // glTF primitive is a Primitive drawn at the instances of every node that places it (two,
  // where some of them mirror: those draw the triangles wound the other way).
  void addGeometry(const std::vector<PlacedPrimitive>& sharing) {
    cancel_.check();
    const PlacedPrimitive& first = sharing.front();
    const tinygltf::Primitive& p = g_.meshes[first.mesh].primitives[first.primitive];
    const std::string at = "/meshes/" + std::to_string(first.mesh) + "/primitives/" + std::to_string(first.primitive);
    const int positionAccessor = attribute(p, "POSITION");
    // The nodes that place each glTF primitive of the geometry, by (mesh, index) in the order
    // first placed.
    std::map<std::pair<int, int>, size_t> slotOf;
    std::vector<std::vector<const PlacedPrimitive*>> byPrimitive;
    uint64_t placements = 0;
    for (const PlacedPrimitive& s : sharing) {
      const auto [it, fresh] = slotOf.try_emplace({s.mesh, s.primitive}, byPrimitive.size());
      if (fresh) byPrimitive.emplace_back();
      byPrimitive[it->second].push_back(&s);
      placements += s.placements().size();
    }
    if (!placements) return;  // an EXT_mesh_gpu_instancing of no instances
    chargeDecoding(p, at, positionAccessor, 1, first.pose());
    if (placements > 1) chargeBytes(checkedMul(placements, sizeof(Instance)), at);
    VertexAttributes a = posedAttributes(p, at, positionAccessor, first.pose());
    const std::vector<uint32_t> kept = finiteElements(triangulate(accessors_.readIndices(p, a.count, at), p.mode), 3, a.position, at);
    if (a.tangent.empty() && !a.normal.empty()) a.tangent = vertexTangents(a, kept, tangentUvSet(p));
    if (placements == 1) {
      const PlacedPrimitive& only = *std::find_if(sharing.begin(), sharing.end(), [](const auto& s) { return !s.placements().empty(); });
      return addPlacedPrimitive(only, a, appendVertices(a, kept, only.placements().front()), 0, 1);
    }
    const GeometryRange forward = appendVertices(a, kept, placementAt(glm::dmat4(1.0)));
    if (!forward.indexCount) return;
    std::optional<GeometryRange> mirrored;  // its triangles wound the other way, made when a placement mirrors
    for (const std::vector<const PlacedPrimitive*>& nodes : byPrimitive) {
      cancel_.check();
      for (const bool mirrors : {false, true}) {
        const uint32_t firstInstance = static_cast<uint32_t>(m_->instances.size());
        for (const PlacedPrimitive* s : nodes)
          for (const Placement& placement : s->placements())
            if (placement.flipWinding == mirrors) m_->instances.push_back(instanceAt(placement));
        const uint32_t count = static_cast<uint32_t>(m_->instances.size()) - firstInstance;
        if (!count) continue;
        if (mirrors && !mirrored) {
          chargeBytes(checkedMul(forward.indexCount, sizeof(uint32_t)), at);
          mirrored = reversedWinding(forward);
        }
        addPlacedPrimitive(*nodes.front(), a, mirrors ? *mirrored : forward, firstInstance, count);
      }
    }
  }

  // Where a geometry's vertices and triangles lie in Model::vertices and Model::indices.
  struct GeometryRange {
    uint32_t firstVertex, vertexCount, firstIndex, indexCount;
  };

  // The attributes' vertices and the kept triangles appended, placed at `placement`.
  GeometryRange appendVertices(const VertexAttributes& a, const std::vector<uint32_t>& kept, const Placement& placement) {
    GeometryRange r{static_cast<uint32_t>(m_->vertices.size()), 0, static_cast<uint32_t>(m_->indices.size()), 0};
    if (a.normal.empty())
      appendFlatShaded(a, kept, placement);
    else
      appendIndexed(a, kept, placement);
    r.vertexCount = static_cast<uint32_t>(m_->vertices.size()) - r.firstVertex;
    r.indexCount = static_cast<uint32_t>(m_->indices.size()) - r.firstIndex;
    return r;
  }

  // A copy of `r`'s triangles, each wound the other way, over the same vertices.
  GeometryRange reversedWinding(const GeometryRange& r) {
    GeometryRange reversed = r;
    reversed.firstIndex = static_cast<uint32_t>(m_->indices.size());
    for (uint32_t t = r.firstIndex; t < r.firstIndex + r.indexCount; t += 3)
      m_->indices.insert(m_->indices.end(), {m_->indices[t], m_->indices[t + 2], m_->indices[t + 1]});
    return reversed;
  }

  // The instance of a placement: its matrices in single precision, the normals' scaled to a
  // largest element of 1 (the shaders normalise normals; a node scaled by 1e-30 keeps finite
  // ones), and 0 where it has none finite (a node scaled by 0), as a vertex's own normal is.
  static Instance instanceAt(const Placement& placement) {
    Instance instance{glm::mat4(placement.world), glm::mat3(0.0f), placement.flipWinding ? -1.0f : 1.0f};
    double largest = 0;
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) largest = std::max(largest, std::abs(placement.normalMatrix[c][r]));
    if (largest > 0 && std::isfinite(largest)) instance.normalMatrix = glm::mat3(placement.normalMatrix / largest);
    return instance;
  }

  // The Primitive of `s`'s glTF primitive over `range`, drawn at `instanceCount` instances from
  // `firstInstance`, with its variant mapping.
  void addPlacedPrimitive(const PlacedPrimitive& s, const VertexAttributes& a, const GeometryRange& range, uint32_t firstInstance,
                          uint32_t instanceCount) {
    if (!range.indexCount) return;
    const tinygltf::Primitive& p = g_.meshes[s.mesh].primitives[s.primitive];
    Primitive prim = primitiveOf(p, a);
    prim.firstIndex = range.firstIndex;
    prim.indexCount = range.indexCount;
    prim.firstVertex = range.firstVertex;
    prim.vertexCount = range.vertexCount;
    prim.firstInstance = firstInstance;
    prim.instanceCount = instanceCount;
    prim.hasTangents = !a.tangent.empty() && !a.normal.empty();
    prim.gltfMesh = s.mesh;
    prim.gltfPrimitive = s.primitive;
    m_->primitives.push_back(prim);
    primitiveMappings_.push_back(mappingOf(p, s.mesh, s.primitive));
  }

  // A glTF primitive's variant mapping, read once however many times it is placed.
  std::shared_ptr<const Model::VariantMapping> mappingOf(const tinygltf::Primitive& p, int meshIndex, int primitiveIndex) {
    auto& mapping = mappingOf_[{meshIndex, primitiveIndex}];
    if (!mapping)
      mapping = std::make_shared<const Model::VariantMapping>(
          variantMapping(p, "/meshes/" + std::to_string(meshIndex) + "/primitives/" + std::to_string(primitiveIndex)));
    return mapping;
  }

  // Points and lines (modes 0-3): read once, placed at every placement in Model::pointsAndLines,
  // without tangents (they have no surface to map) and, without NORMAL, facing the viewer.
  void addPointsOrLines(const tinygltf::Primitive& p, const std::string& at, int positionAccessor, const PlacedPrimitive& placed) {
    cancel_.check();
    const std::vector<Placement>& placements = placed.placements();
    if (placements.empty()) return;  // an EXT_mesh_gpu_instancing of no instances
    chargeElements(p, at, positionAccessor, placements.size());
    chargeDecoding(p, at, positionAccessor, placements.size(), placed.pose());
    const VertexAttributes a = posedAttributes(p, at, positionAccessor, placed.pose());
    const bool points = p.mode == TINYGLTF_MODE_POINTS;
    const std::vector<uint32_t> read = accessors_.readIndices(p, a.count, at);
    const std::vector<uint32_t> kept = finiteElements(points ? read : lineSegments(read, p.mode), points ? 1 : 2, a.position, at);
    if (kept.empty()) return;
    const std::shared_ptr<const Model::VariantMapping> mapping = mappingOf(p, placed.mesh, placed.primitive);
    PointsAndLines& out = m_->pointsAndLines;
    Primitive prim = primitiveOf(p, a);
    prim.indexCount = static_cast<uint32_t>(kept.size());
    for (const Placement& placement : placements) {
      cancel_.check();
      prim.firstIndex = static_cast<uint32_t>(out.indices.size());
      const uint32_t base = static_cast<uint32_t>(out.vertices.size());
      for (uint32_t i = 0; i < a.count; ++i) {
        Vertex v = makeVertex(a, i, placement);
        v.tangent = glm::vec4(0);
        out.vertices.push_back(v);
      }
      for (uint32_t k : kept) out.indices.push_back(base + k);
      (points ? out.points : out.lines).push_back(prim);
      (points ? pointMappings_ : lineMappings_).push_back(mapping);
    }
  }

  // The UV set a primitive's tangent frame follows: its material's normal map's (the texture a
  // frame is for), else the anisotropy texture's, else TEXCOORD_0.
  int tangentUvSet(const tinygltf::Primitive& p) const {
    if (p.material < 0 || p.material >= defaultMaterial_) return 0;
    const Material& m = m_->materials[p.material];
    return m.normal ? m.normal.texCoord : m.anisotropyTexture ? m.anisotropyTexture.texCoord : 0;
  }

  // Per-vertex tangents for a primitive without TANGENT (shading.md, Inputs: glTF's frame), so that
  // a normal map's and anisotropy's frame is smooth across triangles (the per-pixel derivative
  // frame is constant over each and steps between them): each triangle's dp/du, summed at its
  // corners weighted by the corner's angle, orthogonalised to the vertex normal; w makes
  // (n x t) w point along -dp/dv (up the texture, glTF's bitangent). Lengyel's construction, not
  // MikkTSpace (which glTF names and Debian does not package): the two differ at mirrored UV
  // seams, where this one averages both halves. None without the UV set: the derivative frame.
  static std::vector<float> vertexTangents(const VertexAttributes& a, const std::vector<uint32_t>& triangles, int uvSet) {
    const std::vector<float>& uv = uvSet == 1 ? a.uv1 : a.uv0;
    if (uv.empty()) return {};
    std::vector<glm::dvec3> alongU(a.count, glm::dvec3(0)), alongV(a.count, glm::dvec3(0));
    auto position = [&](uint32_t i) { return glm::dvec3(a.position[i * 3], a.position[i * 3 + 1], a.position[i * 3 + 2]); };
    auto texel = [&](uint32_t i) { return glm::dvec2(uv[i * 2], uv[i * 2 + 1]); };
    for (size_t t = 0; t + 3 <= triangles.size(); t += 3) {
      const uint32_t c[3] = {triangles[t], triangles[t + 1], triangles[t + 2]};
      const glm::dvec3 e1 = position(c[1]) - position(c[0]), e2 = position(c[2]) - position(c[0]);
      const glm::dvec2 d1 = texel(c[1]) - texel(c[0]), d2 = texel(c[2]) - texel(c[0]);
      const double det = d1.x * d2.y - d2.x * d1.y;
      if (!(std::abs(det) > 0) || !std::isfinite(det)) continue;
      const glm::dvec3 du = (d2.y * e1 - d1.y * e2) / det, dv = (d1.x * e2 - d2.x * e1) / det;
      for (int k = 0; k < 3; ++k) {
        const glm::dvec3 to1 = position(c[(k + 1) % 3]) - position(c[k]), to2 = position(c[(k + 2) % 3]) - position(c[k]);
        const double l1 = glm::length(to1), l2 = glm::length(to2);
        if (!(l1 > 0 && l2 > 0)) continue;
        const double angle = std::acos(std::clamp(glm::dot(to1, to2) / (l1 * l2), -1.0, 1.0));
        alongU[c[k]] += angle * du;
        alongV[c[k]] += angle * dv;
      }
    }
    std::vector<float> tangents(a.count * 4, 0.0f);
    for (size_t i = 0; i < a.count; ++i) {
      const glm::dvec3 n(a.normal[i * 3], a.normal[i * 3 + 1], a.normal[i * 3 + 2]);
      const glm::dvec3 t = alongU[i] - n * glm::dot(n, alongU[i]);
      const double len = glm::length(t);
      if (!(len > 0) || !std::isfinite(len)) continue;  // no frame: a zero tangent, the map read flat
      const glm::dvec3 unitT = t / len;
      tangents[i * 4] = static_cast<float>(unitT.x), tangents[i * 4 + 1] = static_cast<float>(unitT.y);
      tangents[i * 4 + 2] = static_cast<float>(unitT.z);
      tangents[i * 4 + 3] = glm::dot(glm::cross(n, unitT), alongV[i]) > 0 ? -1.0f : 1.0f;
    }
    return tangents;
  }

  // The Primitive of a glTF primitive: its material (the default one where it names none) and
  // the attributes it has; where its indices lie is the caller's.
  Primitive primitiveOf(const tinygltf::Primitive& p, const VertexAttributes& a) {
    Primitive prim;
    prim.material = p.material >= 0 && p.material < defaultMaterial_ ? p.material : useDefaultMaterial();
    prim.hasUv0 = !a.uv0.empty();
    prim.hasUv1 = !a.uv1.empty();
    prim.hasThickness = !a.thickness.empty();
    prim.hasColor = !a.color.empty();
    return prim;
  }

  // The primitive's attributes in its pose: morphed by the node's weights, then, where skinned,
  // moved by its joints into world space.
  VertexAttributes posedAttributes(const tinygltf::Primitive& p, const std::string& at, int positionAccessor, const MeshPose& pose) const {
    VertexAttributes a = readAttributes(p, at, positionAccessor);
    applyMorphTargets(a, p, pose.weights, accessors_, name_, at);
    if (pose.skins(p)) skinVertices(a, p, *pose.joints, accessors_, name_, at);
    return a;
  }

  VertexAttributes readAttributes(const tinygltf::Primitive& p, const std::string& at, int positionAccessor) const {
    VertexAttributes a;
    a.position = accessors_.readFloats(positionAccessor, 3, at + "/attributes/POSITION");
    a.count = a.position.size() / 3;
    // A vec3 read as 4 components gets `fill` as its fourth (COLOR_0's alpha, TANGENT's w).
    auto optional = [&](const char* name, int comps, float fill) {
      const int acc = attribute(p, name);
      if (acc < 0) return std::vector<float>();
      if (accessors_.accessor(acc, at + "/attributes/" + name).count != a.count)
        throw InputError(where(at + "/attributes/" + name), "count differs from POSITION's");
      std::vector<float> v = accessors_.readFloats(acc, comps, at + "/attributes/" + name);
      if (comps == 4 && tinygltf::GetNumComponentsInType(g_.accessors[acc].type) == 3)
        for (size_t i = 0; i < a.count; ++i) v[i * 4 + 3] = fill;
      return v;
    };
    a.normal = optional("NORMAL", 3, 0);
    a.tangent = optional("TANGENT", 4, 1);
    a.uv0 = optional("TEXCOORD_0", 2, 0);
    a.uv1 = optional("TEXCOORD_1", 2, 0);
    a.color = optional("COLOR_0", 4, 1);
    a.thickness = optional("_THICKNESS", 3, 0);
    // A scalar _THICKNESS is grey.
    if (!a.thickness.empty() && tinygltf::GetNumComponentsInType(g_.accessors[attribute(p, "_THICKNESS")].type) == 1)
      for (size_t i = 0; i < a.count; ++i) a.thickness[i * 3 + 1] = a.thickness[i * 3 + 2] = a.thickness[i * 3];
    return a;
  }

  // The triangles (corners 3), segments (2) or points (1) whose every corner is finite; the
  // others are dropped, never drawn.
  std::vector<uint32_t> finiteElements(const std::vector<uint32_t>& elements, size_t corners, const std::vector<float>& position,
                                       const std::string& at) {
    std::vector<uint32_t> kept;
    kept.reserve(elements.size());
    size_t dropped = 0;
    auto finite = [&](uint32_t v) {
      return std::isfinite(position[v * 3]) && std::isfinite(position[v * 3 + 1]) && std::isfinite(position[v * 3 + 2]);
    };
    for (size_t e = 0; e + corners <= elements.size(); e += corners) {
      if (std::all_of(elements.begin() + e, elements.begin() + e + corners, finite))
        kept.insert(kept.end(), elements.begin() + e, elements.begin() + e + corners);
      else
        ++dropped;
    }
    const char* what = corners == 3 ? " triangles" : corners == 2 ? " line segments" : " points";
    if (dropped) warnings_.add(where(at) + ": " + std::to_string(dropped) + what + " with NaN or infinite positions dropped");
    return kept;
  }

  // Vertex `i` at `placement`; non-finite values become 0, colour and thickness are clamped.
  static Vertex makeVertex(const VertexAttributes& a, uint32_t i, const Placement& placement) {
    Vertex v{};
    v.position = glm::vec3(placement.world * glm::dvec4(a.position[i * 3], a.position[i * 3 + 1], a.position[i * 3 + 2], 1.0));
    if (!a.normal.empty())
      v.normal = glm::vec3(finiteOr(placement.normalMatrix * glm::dvec3(a.normal[i * 3], a.normal[i * 3 + 1], a.normal[i * 3 + 2])));
    if (!a.tangent.empty() && !a.normal.empty()) {
      const glm::dvec3 t = glm::dmat3(placement.world) * glm::dvec3(a.tangent[i * 4], a.tangent[i * 4 + 1], a.tangent[i * 4 + 2]);
      v.tangent = glm::vec4(glm::vec3(finiteOr(t)), (a.tangent[i * 4 + 3] < 0) != placement.flipWinding ? -1.0f : 1.0f);
    }
    if (!a.uv0.empty()) v.uv0 = finiteOr(glm::vec2(a.uv0[i * 2], a.uv0[i * 2 + 1]));
    if (!a.uv1.empty()) v.uv1 = finiteOr(glm::vec2(a.uv1[i * 2], a.uv1[i * 2 + 1]));
    const auto& c = a.color;
    v.color = c.empty() ? glm::vec4(1) : glm::clamp(finiteOr(glm::vec4(c[i * 4], c[i * 4 + 1], c[i * 4 + 2], c[i * 4 + 3])), 0.0f, 1.0f);
    const auto& k = a.thickness;
    v.thickness = k.empty() ? glm::vec3(1) : glm::clamp(finiteOr(glm::vec3(k[i * 3], k[i * 3 + 1], k[i * 3 + 2])), 0.0f, 1.0f);
    return v;
  }

  // Without normals: flat face normals, so every triangle gets three vertices of its own.
  void appendFlatShaded(const VertexAttributes& attributes, const std::vector<uint32_t>& kept, const Placement& placement) {
    for (size_t t = 0; t < kept.size(); t += 3) {
      Vertex a = makeVertex(attributes, kept[t], placement), b = makeVertex(attributes, kept[t + 1], placement),
             c = makeVertex(attributes, kept[t + 2], placement);
      uint32_t source[3] = {kept[t], kept[t + 1], kept[t + 2]};
      if (placement.flipWinding) {
        std::swap(b, c);
        std::swap(source[1], source[2]);
      }
      const glm::dvec3 fn = glm::cross(glm::dvec3(b.position - a.position), glm::dvec3(c.position - a.position));
      const double len = glm::length(fn);
      a.normal = b.normal = c.normal = len > 0 && std::isfinite(len) ? glm::vec3(fn / len) : glm::vec3(0);
      const uint32_t first = static_cast<uint32_t>(m_->vertices.size());
      m_->vertices.insert(m_->vertices.end(), {a, b, c});
      m_->vertexSource.insert(m_->vertexSource.end(), source, source + 3);
      m_->indices.insert(m_->indices.end(), {first, first + 1, first + 2});
    }
  }

  // With normals: the primitive's vertices once each, and its triangles indexing them.
  void appendIndexed(const VertexAttributes& attributes, const std::vector<uint32_t>& kept, const Placement& placement) {
    const uint32_t base = static_cast<uint32_t>(m_->vertices.size());
    for (uint32_t i = 0; i < attributes.count; ++i) {
      m_->vertices.push_back(makeVertex(attributes, i, placement));
      m_->vertexSource.push_back(i);
    }
    const bool flip = placement.flipWinding;
    for (size_t t = 0; t < kept.size(); t += 3)
      m_->indices.insert(m_->indices.end(), {base + kept[t], base + kept[flip ? t + 2 : t + 1], base + kept[flip ? t + 1 : t + 2]});
  }

  template <typename V>
  static V finiteOr(V v) {
    for (int i = 0; i < V::length(); ++i)
      if (!std::isfinite(v[i])) return V(0);
    return v;
  }

  int useDefaultMaterial() {
    usesDefaultMaterial_ = true;
    return defaultMaterial_;
  }

  // The attributes readAttributes reads; chargePrimitive counts exactly these.
  static constexpr const char* kDecodedAttributes[] = {"POSITION",   "NORMAL",  "TANGENT",   "TEXCOORD_0",
                                                       "TEXCOORD_1", "COLOR_0", "_THICKNESS"};

  const tinygltf::Model& g_;
  std::string name_;
  AccessorReader accessors_{g_, name_};
  Warnings& warnings_;
  ModelLimits limits_;
  const Cancellation& cancel_;
  uint64_t nodeInstances_ = 0, decodedBytes_ = 0;
  uint64_t elementsPlaced_ = 0;  // triangles, segments and points charged so far (chargePrimitive)
  std::optional<AnimationTime> animation_;
  std::optional<NodePoses> poses_;                       // every node's transform and weights in the pose drawn
  std::vector<std::optional<glm::dmat4>> worlds_;        // worldOf's, by node
  std::vector<int> parents_;                             // by node: the first that names it a child; -1 for none
  std::map<int, std::vector<glm::dmat4>> jointsOfSkin_;  // jointsOf's, by skin
  const ChargeBytes charge_ = [this](std::optional<uint64_t> bytes, const std::string& at) { chargeBytes(bytes, at); };
  Model* m_ = nullptr;
  // KHR_materials_pbrSpecularGlossiness: the images converted so far, by their sources and
  // factors (base colour, metallic-roughness), and the decoding they may still spend.
  std::map<std::vector<float>, std::pair<TextureRef, TextureRef>> convertedTextures_;
  uint64_t conversionBudget_ = limits_.textures.maxDecodedBytes;
  int defaultMaterial_ = 0;
  using MappingList = std::vector<std::shared_ptr<const Model::VariantMapping>>;
  MappingList primitiveMappings_;                                                          // by Model::primitives: variantMapping's
  MappingList pointMappings_, lineMappings_;                                               // by PointsAndLines::points, ::lines
  std::map<std::pair<int, int>, std::shared_ptr<const Model::VariantMapping>> mappingOf_;  // by glTF mesh and primitive
  std::map<GeometryKey, size_t> geometryIndex_;                                            // in geometries_
  std::vector<std::vector<PlacedPrimitive>> geometries_;  // each geometry's placed glTF primitives, in the order first placed
  bool usesDefaultMaterial_ = false;
};

}  // namespace

std::shared_ptr<const Model> loadModel(const std::vector<uint8_t>& bytes, const std::string& name, const FileResolver& resolver,
                                       Warnings& warnings, const ModelLimits& limits, const Cancellation& cancel,
                                       const std::optional<AnimationTime>& animation) {
  try {
    const tinygltf::Model gltf = parseGltf(bytes, name, resolver, limits, cancel);
    return Loader(gltf, name, warnings, limits, cancel, animation).load();
  } catch (const nlohmann::json::exception& e) {
    // A value of the wrong JSON type where a decoder expected another: the file's fault.
    throw InputError(name, std::string("malformed glTF: ") + e.what());
  }
}

}  // namespace lucent
