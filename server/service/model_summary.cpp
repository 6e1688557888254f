#include "service/model_summary.h"

#include "scene/scene_description.h"

namespace lucent {
namespace {

// The model's animations: name and keyframe span, by index.
nlohmann::json animationsJson(const std::vector<AnimationClip>& clips) {
  nlohmann::json list = nlohmann::json::array();
  for (const AnimationClip& c : clips) list.push_back({{"name", c.name}, {"start", c.start}, {"end", c.end}});
  return list;
}

const char* alphaModeName(AlphaMode mode) {
  switch (mode) {
    case AlphaMode::Mask: return "MASK";
    case AlphaMode::Blend: return "BLEND";
    case AlphaMode::Opaque: break;
  }
  return "OPAQUE";
}

// The extensions whose values differ from glTF's defaults (the loader keeps values, not names):
// those that change how the material is drawn.
nlohmann::json extensionsOf(const Material& m) {
  const std::pair<const char*, bool> uses[] = {
      {"KHR_materials_unlit", m.unlit},
      {"KHR_materials_emissive_strength", m.emissiveStrength != 1},
      {"KHR_materials_ior", m.ior != 1.5f},
      {"KHR_materials_specular",
       m.specularFactor != 1 || m.specularColorFactor != glm::vec3(1) || m.specularTexture || m.specularColorTexture},
      {"KHR_materials_transmission", m.transmission > 0},
      {"KHR_materials_volume", m.volume.has_value()},
      {"KHR_materials_clearcoat", m.clearcoatFactor > 0},
      {"KHR_materials_sheen", m.sheenColorFactor != glm::vec3(0)},
      {"KHR_materials_iridescence", m.iridescenceFactor > 0},
      {"KHR_materials_anisotropy", m.anisotropyStrength > 0},
      {"LUCENT_materials_translucency", m.translucency.has_value()},
  };
  nlohmann::json list = nlohmann::json::array();
  for (const auto& [name, used] : uses)
    if (used) list.push_back(name);
  return list;
}

}  // namespace

nlohmann::json materialSummary(const Material& m, int index) {
  nlohmann::json textures = nlohmann::json::array();
  for (size_t s = 0; s < kTextureSlotCount; ++s)
    if (m.*textureSlotOf(TextureSlot(s))) textures.push_back(textureSlotName(TextureSlot(s)));
  // Translucent as the glTF leaves it (scene.md "materials"): by its own extension, or by volume.
  const nlohmann::json translucency = m.translucency ? nlohmann::json("LUCENT_materials_translucency")
                                      : m.volume     ? nlohmann::json("KHR_materials_volume")
                                                     : nlohmann::json(nullptr);
  return {{"index", index},
          {"name", m.name},
          {"textures", textures},
          {"translucency", translucency},
          {"extensions", extensionsOf(m)},
          {"alphaMode", alphaModeName(m.alphaMode)}};
}

nlohmann::json modelSummary(const std::string& id, const std::string& name, const Model& m) {
  nlohmann::json materials = nlohmann::json::array();
  for (size_t i = 0; i < m.materials.size(); ++i)
    if (m.materials[i].copyOf < 0) materials.push_back(materialSummary(m.materials[i], int(i)));  // not a variant's copy
  const Bounds& b = m.bounds;
  return {{"id", id},
          {"name", name},
          {"triangles", m.triangleCount()},
          {"variants", m.variants},
          {"animations", animationsJson(m.animations)},
          {"materials", materials},
          {"bounds", {{"center", {b.center.x, b.center.y, b.center.z}}, {"radius", b.radius}}}};
}

}  // namespace lucent
