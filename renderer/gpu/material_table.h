#pragma once
// The material table of a frame (MaterialData, one a glTF material): the resolved materials
// with their textures made resident, and the texture descriptors the G-buffer pass binds.
#include <vector>

#include <vulkan/vulkan_raii.hpp>

#include "core/cancellation.h"
#include "core/file_resolver.h"
#include "gpu/gpu_scene.h"
#include "gpu/gpu_types.h"
#include "gpu/sampler_cache.h"
#include "image/texture_decode.h"
#include "scene/resolved_scene.h"

namespace lucent {

// The views a frame samples textures in: the camera's, and the shadow maps', which sample a
// masked material's base colour alone (shadow.frag).
struct SamplingViews {
  SamplingView camera;
  std::vector<SamplingView> shadowMaps;
};

// Materials no primitive draws keep their defaults, and their textures are never decoded; the
// others' are made resident from the finest level `views` can sample (finest_mip_level.h).
// `sceneFiles` supplies the thickness textures the scene names; `cancel` is checked before each
// material's textures are decoded.
std::vector<gpu::MaterialData> materialTable(GpuScene& gpu, const ResolvedScene& scene, const SamplingViews& views,
                                             const FileResolver& sceneFiles, const TextureLimits& limits, const Cancellation& cancel);

// SLOT_COUNT descriptors a material: its texture, or `placeholder` (white) where it has none.
std::vector<vk::DescriptorImageInfo> slotTextures(const std::vector<gpu::MaterialData>& materials, const GpuScene& gpu,
                                                  SamplerCache& samplers, const Image& placeholder);

}  // namespace lucent
