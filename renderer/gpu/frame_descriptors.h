#pragma once
// FrameDescriptors: the descriptor sets of one frame, all from one pool that goes with the
// frame (the sets are the pool's: dropping it frees them).
#include <cstdint>
#include <vector>

#include <vulkan/vulkan_raii.hpp>

#include "gpu/vulkan_context.h"

namespace lucent {

// The buffers a frame's passes bind, rewritten every frame (gpu_types.h).
struct FrameBuffers {
  const Buffer& frame;      // FrameData
  const Buffer& materials;  // MaterialData[]
  const Buffer& lights;     // LightData[]
  const Buffer& counters;   // Counters
};

// The environment's two textures (shading.md I2), bound by the passes that light: the
// prefiltered levels and the BRDF table, or a placeholder for each when there is none.
struct EnvironmentTextures {
  vk::DescriptorImageInfo specular, brdfLut;
};

// The shadow maps (shading.md S1-S4), bound by the passes that light: the maps with their
// comparison sampler (or a placeholder) and the buffer of their views.
struct ShadowBindings {
  vk::DescriptorImageInfo maps;
  const Buffer& views;  // ShadowView[]
};

class FrameDescriptors {
 public:
  // Room for every pass of a frame that draws `materialCount` materials.
  FrameDescriptors(const vk::raii::Device& device, uint32_t materialCount);

  vk::DescriptorSet allocate(const vk::raii::DescriptorSetLayout& layout);
  std::vector<vk::DescriptorSet> allocate(const vk::raii::DescriptorSetLayout& layout, uint32_t count);

 private:
  const vk::raii::Device& device_;
  vk::raii::DescriptorPool pool_;
};

// A binding of `count` descriptors of `type` seen by `stages`.
inline vk::DescriptorSetLayoutBinding layoutBinding(int index, vk::DescriptorType type, vk::ShaderStageFlags stages, int count = 1) {
  return vk::DescriptorSetLayoutBinding(static_cast<uint32_t>(index), type, static_cast<uint32_t>(count), stages);
}

}  // namespace lucent
