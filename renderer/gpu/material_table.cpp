#include "gpu/material_table.h"

#include <cmath>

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

gpu::TextureSlot textureSlot(GpuScene& gpu, const TextureRef& ref, bool srgb, const TextureLimits& limits) {
  gpu::TextureSlot slot;
  if (!ref) return slot;
  const Model& model = gpu.model();
  const ModelTexture& tex = model.textures[ref.texture];
  const ModelImage& image = model.images[tex.image];
  const int index = gpu.texture("gltf:" + std::to_string(tex.image), srgb, tex.sampler, image.encoded, image.name, limits);
  slot.indexTexCoord = {index, ref.texCoord, 0, 0};
  slot.uvRow0 = row(ref.uvTransform, 0);
  slot.uvRow1 = row(ref.uvTransform, 1);
  return slot;
}

// The clear coat of shading.md C0; a material without keeps clearcoat 0 and decodes none of its textures.
void setClearcoat(gpu::MaterialData& d, GpuScene& gpu, const Material& m, const TextureLimits& limits) {
  d.clearcoat = m.clearcoatFactor;
  d.clearcoatRoughness = m.clearcoatRoughnessFactor;
  d.clearcoatNormalScale = m.clearcoatNormalScale;
  d.slots[gpu::SLOT_CLEARCOAT] = textureSlot(gpu, m.clearcoatTexture, false, limits);
  d.slots[gpu::SLOT_CLEARCOAT_ROUGHNESS] = textureSlot(gpu, m.clearcoatRoughnessTexture, false, limits);
  d.slots[gpu::SLOT_CLEARCOAT_NORMAL] = textureSlot(gpu, m.clearcoatNormalTexture, false, limits);
}

// The sheen of shading.md H0; a material without keeps a black sheen and decodes none of its textures.
void setSheen(gpu::MaterialData& d, GpuScene& gpu, const Material& m, const TextureLimits& limits) {
  d.sheenColor = m.sheenColorFactor;
  d.sheenRoughness = m.sheenRoughnessFactor;
  d.slots[gpu::SLOT_SHEEN_COLOR] = textureSlot(gpu, m.sheenColorTexture, true, limits);
  d.slots[gpu::SLOT_SHEEN_ROUGHNESS] = textureSlot(gpu, m.sheenRoughnessTexture, false, limits);
}

// The thin film of shading.md K0; a material without keeps iridescence 0 and decodes none of its textures.
void setIridescence(gpu::MaterialData& d, GpuScene& gpu, const Material& m, const TextureLimits& limits) {
  d.iridescence = m.iridescenceFactor;
  d.iridescenceIor = m.iridescenceIor;
  d.iridescenceThicknessMinimum = m.iridescenceThicknessMinimum;
  d.iridescenceThicknessMaximum = m.iridescenceThicknessMaximum;
  d.slots[gpu::SLOT_IRIDESCENCE] = textureSlot(gpu, m.iridescenceTexture, false, limits);
  d.slots[gpu::SLOT_IRIDESCENCE_THICKNESS] = textureSlot(gpu, m.iridescenceThicknessTexture, false, limits);
}

// The anisotropy of shading.md N0; a material without keeps strength 0 and decodes no texture.
void setAnisotropy(gpu::MaterialData& d, GpuScene& gpu, const Material& m, const TextureLimits& limits) {
  d.anisotropy = m.anisotropyStrength;
  d.anisotropyRotation = {std::cos(m.anisotropyRotation), std::sin(m.anisotropyRotation)};
  d.slots[gpu::SLOT_ANISOTROPY] = textureSlot(gpu, m.anisotropyTexture, false, limits);
}

// A thickness map the scene names (not the glTF), read through this request's `files` and kept
// by its content: the GpuScene outlives the request, and another request's file of the same
// name is another image.
gpu::TextureSlot sceneTextureSlot(GpuScene& gpu, const ResolvedTranslucency& t, const FileResolver& files, const TextureLimits& limits) {
  const std::vector<uint8_t> bytes = files.read(t.sceneTextureUri);
  const int index = gpu.texture("scene:" + sha256Hex(bytes.data(), bytes.size()), false, SamplerState{}, bytes, t.sceneTextureUri, limits);
  gpu::TextureSlot slot;
  slot.indexTexCoord = {index, t.sceneTexCoord, 0, 0};
  return slot;
}

// The translucency of shading.md T1-T3: its parameters and where t comes from.
void setTranslucency(gpu::MaterialData& d, GpuScene& gpu, const Material& m, const ResolvedTranslucency& t, const FileResolver& files,
                     const TextureLimits& limits) {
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
      d.slots[gpu::SLOT_THICKNESS] = textureSlot(gpu, t.texture, false, limits);
      break;
    case ThicknessKind::Texture:
      d.thicknessMode = gpu::THICKNESS_TEXTURE;
      d.slots[gpu::SLOT_THICKNESS] =
          t.sceneTextureUri.empty() ? textureSlot(gpu, t.texture, false, limits) : sceneTextureSlot(gpu, t, files, limits);
      break;
    case ThicknessKind::Bake: break;  // refused above
  }
}

std::vector<gpu::MaterialData> materialTableOf(GpuScene& gpu, const ResolvedScene& scene, const FileResolver& files,
                                               const TextureLimits& limits, const Cancellation& cancel) {
  const Model& model = gpu.model();
  const std::vector<bool> drawn = model.drawnMaterials();
  std::vector<gpu::MaterialData> table(model.materials.size());
  for (size_t i = 0; i < model.materials.size(); ++i) {
    if (!drawn[i]) continue;
    cancel.check();
    const Material& m = scene.materials[i].base;
    gpu::MaterialData& d = table[i];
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
    d.slots[gpu::SLOT_BASE_COLOR] = textureSlot(gpu, m.baseColor, true, limits);
    d.slots[gpu::SLOT_METALLIC_ROUGHNESS] = textureSlot(gpu, m.metallicRoughness, false, limits);
    d.slots[gpu::SLOT_NORMAL] = textureSlot(gpu, m.normal, false, limits);
    d.slots[gpu::SLOT_OCCLUSION] = textureSlot(gpu, m.occlusion, false, limits);
    d.slots[gpu::SLOT_EMISSIVE] = textureSlot(gpu, m.emissive, true, limits);
    d.slots[gpu::SLOT_TRANSMISSION] = textureSlot(gpu, m.transmissionTexture, false, limits);
    d.specularColor = f0FromIor(m.ior) * m.specularColorFactor;
    d.specular = m.specularFactor;
    d.slots[gpu::SLOT_SPECULAR] = textureSlot(gpu, m.specularTexture, false, limits);
    d.slots[gpu::SLOT_SPECULAR_COLOR] = textureSlot(gpu, m.specularColorTexture, true, limits);
    if (m.clearcoatFactor > 0) setClearcoat(d, gpu, m, limits);
    if (m.sheenColorFactor != glm::vec3(0)) setSheen(d, gpu, m, limits);
    if (m.iridescenceFactor > 0) setIridescence(d, gpu, m, limits);
    if (m.anisotropyStrength > 0) setAnisotropy(d, gpu, m, limits);
    if (const auto& t = scene.materials[i].translucency) setTranslucency(d, gpu, m, *t, files, limits);
  }
  return table;
}

}  // namespace

// The table's new images are decoded together once every slot is known (GpuScene::uploadPending).
std::vector<gpu::MaterialData> materialTable(GpuScene& gpu, const ResolvedScene& scene, const FileResolver& files,
                                             const TextureLimits& limits, const Cancellation& cancel) {
  try {
    std::vector<gpu::MaterialData> table = materialTableOf(gpu, scene, files, limits, cancel);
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
