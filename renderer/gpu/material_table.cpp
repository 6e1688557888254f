#include "gpu/material_table.h"

#include <cmath>
#include <limits>
#include <optional>

#include "core/content_hash.h"
#include "core/invariant.h"

namespace lucent {
namespace {

glm::vec4 row(const glm::mat3& m, int r) { return {m[0][r], m[1][r], m[2][r], 0}; }

// shading.md F1: a dielectric's reflectance at normal incidence from its index of refraction,
// in double so that glTF's 1.5 gives exactly the float 0.04 of a material without the extension.
float f0FromIor(float ior) {
  const double r = (double(ior) - 1) / (double(ior) + 1);
  return static_cast<float>(r * r);
}

// The textures of one material: each made resident from the finest level a pixel of the
// frame's views can sample on the material's surfaces (finest_mip_level.h), worked out when its
// first texture asks.
class MaterialTextures {
 public:
  MaterialTextures(GpuScene& gpu, const SamplingViews& views, const TextureLimits& limits, int material)
      : gpu_(gpu), views_(views), limits_(limits), material_(material) {}

  // `inShadowMaps`: the shadow maps sample it too (a masked material's base colour: shadow.frag).
  gpu::TextureSlot slot(const TextureRef& ref, bool srgb, bool inShadowMaps = false) {
    if (!ref) return {};
    const Model& model = gpu_.model();
    const ModelTexture& tex = model.textures[ref.texture];
    const ModelImage& image = model.images[tex.image];
    return resident("gltf:" + std::to_string(tex.image), tex.sampler, image.encoded, image.name, ref, srgb, inShadowMaps);
  }

  // An image the scene names (not the glTF) on `ref`'s texture coordinates, with the sampler of
  // the glTF texture it replaces (the default where there is none), read through this
  // request's `files` and kept by its content: the GpuScene outlives the request, and another
  // request's file of the same name is another image.
  gpu::TextureSlot sceneSlot(const std::string& uri, const TextureRef& ref, bool srgb, bool inShadowMaps, const FileResolver& files) {
    const std::vector<uint8_t> bytes = files.read(uri);
    const SamplerState sampler = ref ? gpu_.model().textures[ref.texture].sampler : SamplerState{};
    return resident(std::string(kSceneImageKey) + sha256Hex(bytes.data(), bytes.size()), sampler, bytes, uri, ref, srgb, inShadowMaps);
  }

  // A texture slot of shading.md's core material: the scene's image where it gives one, else the glTF's.
  gpu::TextureSlot slot(const ResolvedMaterial& m, TextureSlot s, bool srgb, bool inShadowMaps, const FileResolver& files) {
    const TextureRef& ref = m.base.*textureSlotOf(s);
    const std::string& uri = m.sceneTextureUris[size_t(s)];
    return uri.empty() ? slot(ref, srgb, inShadowMaps) : sceneSlot(uri, ref, srgb, inShadowMaps, files);
  }

 private:
  // The slot of image `key` (its bytes `encoded`, `name` for errors) sampled on `ref`'s texture
  // coordinates and transform, resident from the finest level the frame can sample.
  gpu::TextureSlot resident(const std::string& key, const SamplerState& sampler, const std::vector<uint8_t>& encoded,
                            const std::string& name, const TextureRef& ref, bool srgb, bool inShadowMaps) {
    const double uv = gpu_.holdsEveryLevel(key, srgb, sampler) ? 0 : uvPerPixel(ref.texCoord, inShadowMaps);
    gpu::TextureSlot slot;
    slot.indexTexCoord = {gpu_.texture(key, srgb, sampler, encoded, name, limits_, {uv, ref.uvTransform}), ref.texCoord, 0, 0};
    slot.uvRow0 = row(ref.uvTransform, 0);
    slot.uvRow1 = row(ref.uvTransform, 1);
    return slot;
  }

  // The least change of UV set `texCoord` from one pixel to the next of the camera (and of the
  // shadow maps) on the material's surfaces: 0 where a point or line draws it.
  double uvPerPixel(int texCoord, bool inShadowMaps) {
    if (texCoord < 0 || texCoord > 1) return 0;
    std::optional<double>& known = known_[texCoord][inShadowMaps];
    if (!known) known = leastUvPerPixel(texCoord, inShadowMaps);
    return *known;
  }

  double leastUvPerPixel(int texCoord, bool inShadowMaps) {
    const Model& model = gpu_.model();
    double least = std::numeric_limits<double>::infinity();
    model.pointsAndLines.forEachPrimitive([&](const Primitive& p) { least = p.material == material_ ? 0 : least; });
    std::vector<PixelDensity> densities;  // of each view at each placement
    for (const uint32_t i : gpu_.primitivesOf(material_)) {
      if (least == 0) break;
      const Primitive& p = model.primitives[i];
      densities.clear();
      for (uint32_t k = p.firstInstance; k < p.firstInstance + p.instanceCount; ++k) {
        const glm::dmat4 place(model.instances[k].world);
        densities.push_back(pixelDensity(views_.camera, place));
        if (inShadowMaps)
          for (const SamplingView& map : views_.shadowMaps) densities.push_back(pixelDensity(map, place));
      }
      for (const UvCluster& c : gpu_.uvClusters(i))
        for (const PixelDensity& d : densities) {
          const double most = d.mostWithin(c.lo, c.hi), spread = c.least[texCoord] / most;
          least = std::isinf(most) || std::isnan(spread) ? 0 : std::min(least, spread);  // NaN: a view of no pixels
        }
    }
    return least;
  }

  GpuScene& gpu_;
  const SamplingViews& views_;
  const TextureLimits& limits_;
  int material_;
  std::optional<double> known_[2][2];  // by texCoord and inShadowMaps
};

// The clear coat of shading.md C0; a material without keeps clearcoat 0 and decodes none of its textures.
void setClearcoat(gpu::MaterialData& d, MaterialTextures& textures, const Material& m) {
  d.clearcoat = m.clearcoatFactor;
  d.clearcoatRoughness = m.clearcoatRoughnessFactor;
  d.clearcoatNormalScale = m.clearcoatNormalScale;
  d.slots[gpu::SLOT_CLEARCOAT] = textures.slot(m.clearcoatTexture, false);
  d.slots[gpu::SLOT_CLEARCOAT_ROUGHNESS] = textures.slot(m.clearcoatRoughnessTexture, false);
  d.slots[gpu::SLOT_CLEARCOAT_NORMAL] = textures.slot(m.clearcoatNormalTexture, false);
}

// The sheen of shading.md H0; a material without keeps a black sheen and decodes none of its textures.
void setSheen(gpu::MaterialData& d, MaterialTextures& textures, const Material& m) {
  d.sheenColor = m.sheenColorFactor;
  d.sheenRoughness = m.sheenRoughnessFactor;
  d.slots[gpu::SLOT_SHEEN_COLOR] = textures.slot(m.sheenColorTexture, true);
  d.slots[gpu::SLOT_SHEEN_ROUGHNESS] = textures.slot(m.sheenRoughnessTexture, false);
}

// The thin film of shading.md K0; a material without keeps iridescence 0 and decodes none of its textures.
void setIridescence(gpu::MaterialData& d, MaterialTextures& textures, const Material& m) {
  d.iridescence = m.iridescenceFactor;
  d.iridescenceIor = m.iridescenceIor;
  d.iridescenceThicknessMinimum = m.iridescenceThicknessMinimum;
  d.iridescenceThicknessMaximum = m.iridescenceThicknessMaximum;
  d.slots[gpu::SLOT_IRIDESCENCE] = textures.slot(m.iridescenceTexture, false);
  d.slots[gpu::SLOT_IRIDESCENCE_THICKNESS] = textures.slot(m.iridescenceThicknessTexture, false);
}

// The anisotropy of shading.md N0; a material without keeps strength 0 and decodes no texture.
void setAnisotropy(gpu::MaterialData& d, MaterialTextures& textures, const Material& m) {
  d.anisotropy = m.anisotropyStrength;
  d.anisotropyRotation = {std::cos(m.anisotropyRotation), std::sin(m.anisotropyRotation)};
  d.slots[gpu::SLOT_ANISOTROPY] = textures.slot(m.anisotropyTexture, false);
}

// The translucency of shading.md T1-T3: its parameters and where t comes from.
void setTranslucency(gpu::MaterialData& d, MaterialTextures& textures, const Material& m, const ResolvedTranslucency& t,
                     const FileResolver& files) {
  d.translucency = {float(t.power), float(t.distortion), float(t.ambient), float(t.scale)};
  d.tint = glm::vec3(t.tint);
  d.wrap = glm::vec3(t.wrap);
  d.diffuseScale = float(t.diffuseScale);
  LUCENT_CHECK(t.thickness != ThicknessKind::Bake,
               "material '" + m.name + "': a bake is resolved to a map or vertex values before the frame is rendered");
  switch (t.thickness) {
    case ThicknessKind::Constant:
      d.thicknessMode = gpu::THICKNESS_CONSTANT;
      d.thickness = glm::vec3(t.constant);
      break;
    case ThicknessKind::Vertex: d.thicknessMode = gpu::THICKNESS_VERTEX; break;
    case ThicknessKind::Volume:
      d.thicknessMode = gpu::THICKNESS_VOLUME;
      d.thickness = m.volume->attenuationColor;
      d.volumeThickness = m.volume->thicknessFactor;
      d.attenuationDistance = m.volume->attenuationDistance;
      d.slots[gpu::SLOT_THICKNESS] = textures.slot(t.texture, false);
      break;
    case ThicknessKind::Texture:
      d.thicknessMode = gpu::THICKNESS_TEXTURE;
      d.slots[gpu::SLOT_THICKNESS] = t.sceneTextureUri.empty() ? textures.slot(t.texture, false)
                                                               : textures.sceneSlot(t.sceneTextureUri, t.texture, false, false, files);
      break;
    case ThicknessKind::Bake: break;  // refused above
  }
}

std::vector<gpu::MaterialData> materialTableOf(GpuScene& gpu, const ResolvedScene& scene, const SamplingViews& views,
                                               const FileResolver& files, const TextureLimits& limits, const Cancellation& cancel) {
  const Model& model = gpu.model();
  const std::vector<bool> drawn = model.drawnMaterials();
  LUCENT_CHECK(scene.materials.size() == model.materials.size(), "the scene resolves each of the model's materials, in its order");
  std::vector<gpu::MaterialData> table(model.materials.size());
  for (size_t i = 0; i < model.materials.size(); ++i) {
    if (!drawn[i]) continue;
    cancel.check();
    const ResolvedMaterial& resolved = scene.materials[i];
    const Material& m = resolved.base;
    gpu::MaterialData& d = table[i];
    MaterialTextures textures(gpu, views, limits, int(i));
    d.baseColorFactor = m.baseColorFactor;
    d.emissive = m.emissiveFactor * m.emissiveStrength;
    d.alphaCutoff = m.alphaMode == AlphaMode::Mask ? m.alphaCutoff : -1.0f;  // BLEND is blended (the forward pass), not cut
    d.alphaBlend = m.alphaMode == AlphaMode::Blend ? 1 : 0;
    d.metallic = m.metallicFactor;
    d.roughness = m.roughnessFactor;
    d.normalScale = m.normalScale;
    d.occlusionStrength = m.occlusionStrength;
    d.doubleSided = m.doubleSided ? 1 : 0;
    d.unlit = m.unlit ? 1 : 0;
    d.transmission = m.transmission;
    d.slots[gpu::SLOT_BASE_COLOR] = textures.slot(resolved, TextureSlot::BaseColor, true, m.alphaMode == AlphaMode::Mask, files);
    d.slots[gpu::SLOT_METALLIC_ROUGHNESS] = textures.slot(resolved, TextureSlot::MetallicRoughness, false, false, files);
    d.slots[gpu::SLOT_NORMAL] = textures.slot(resolved, TextureSlot::Normal, false, false, files);
    d.slots[gpu::SLOT_OCCLUSION] = textures.slot(resolved, TextureSlot::Occlusion, false, false, files);
    d.slots[gpu::SLOT_EMISSIVE] = textures.slot(resolved, TextureSlot::Emissive, true, false, files);
    d.slots[gpu::SLOT_TRANSMISSION] = textures.slot(m.transmissionTexture, false);
    d.specularColor = f0FromIor(m.ior) * m.specularColorFactor;
    d.specular = m.specularFactor;
    d.slots[gpu::SLOT_SPECULAR] = textures.slot(m.specularTexture, false);
    d.slots[gpu::SLOT_SPECULAR_COLOR] = textures.slot(m.specularColorTexture, true);
    if (m.clearcoatFactor > 0) setClearcoat(d, textures, m);
    if (m.sheenColorFactor != glm::vec3(0)) setSheen(d, textures, m);
    if (m.iridescenceFactor > 0) setIridescence(d, textures, m);
    if (m.anisotropyStrength > 0) setAnisotropy(d, textures, m);
    if (const auto& t = resolved.translucency) setTranslucency(d, textures, m, *t, files);
  }
  return table;
}

}  // namespace

// The table's new images are decoded together once every slot is known (GpuScene::uploadPending).
std::vector<gpu::MaterialData> materialTable(GpuScene& gpu, const ResolvedScene& scene, const SamplingViews& views,
                                             const FileResolver& files, const TextureLimits& limits, const Cancellation& cancel) {
  try {
    std::vector<gpu::MaterialData> table = materialTableOf(gpu, scene, views, files, limits, cancel);
    gpu.uploadPending(cancel);
    return table;
  } catch (...) {
    gpu.discardPending();
    throw;
  }
}

std::vector<vk::DescriptorImageInfo> slotTextures(const std::vector<gpu::MaterialData>& materials, const GpuScene& gpu,
                                                  SamplerCache& samplers, const Image& placeholder) {
  std::vector<vk::DescriptorImageInfo> infos;
  for (const gpu::MaterialData& m : materials)
    for (const gpu::TextureSlot& slot : m.slots) {
      const int index = slot.indexTexCoord.x;
      infos.push_back(index < 0 ? vk::DescriptorImageInfo(*samplers.sampler({}), *placeholder.view, vk::ImageLayout::eShaderReadOnlyOptimal)
                                : vk::DescriptorImageInfo(*samplers.sampler(gpu.textures()[index].sampler),
                                                          *gpu.textures()[index].image->view, vk::ImageLayout::eShaderReadOnlyOptimal));
    }
  return infos;
}

}  // namespace lucent
