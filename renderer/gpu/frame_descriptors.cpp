#include "gpu/frame_descriptors.h"

#include <array>

#include "gpu/gpu_types.h"

namespace lucent {
namespace {

// What the passes of one frame bind: the G-buffer pass the frame and material buffers (set 0)
// and SLOT_COUNT textures a material (set 1); the lighting pass the frame, material, light
// and counter buffers, the depth, the environment's two textures, the shadow maps and their
// views, the G-buffer and its layers, its output and the AOVs; the forward pass the frame, material, light
// and shadow-view buffers, the environment's textures and the shadow maps (and the G-buffer
// pass's material sets, as the shadow pass does); each post pass at most one sampled and two
// storage images.
vk::raii::DescriptorPool framePool(const vk::raii::Device& device, uint32_t materialCount) {
  using T = vk::DescriptorType;
  const std::array sizes = {vk::DescriptorPoolSize(T::eUniformBuffer, 3), vk::DescriptorPoolSize(T::eStorageBuffer, 9),
                            vk::DescriptorPoolSize(T::eCombinedImageSampler, materialCount * gpu::SLOT_COUNT + 10),
                            vk::DescriptorPoolSize(T::eStorageImage, gpu::AOV_COUNT + gpu::GBUFFER_LAYER_TARGETS + 9)};
  const uint32_t sets = 5 + materialCount;  // G-buffer, lighting, forward, resolve, FXAA, and one a material
  return vk::raii::DescriptorPool(device, vk::DescriptorPoolCreateInfo({}, sets, sizes));
}

}  // namespace

FrameDescriptors::FrameDescriptors(const vk::raii::Device& device, uint32_t materialCount)
    : device_(device), pool_(framePool(device, materialCount)) {}

vk::DescriptorSet FrameDescriptors::allocate(const vk::raii::DescriptorSetLayout& layout) { return allocate(layout, 1).front(); }

std::vector<vk::DescriptorSet> FrameDescriptors::allocate(const vk::raii::DescriptorSetLayout& layout, uint32_t count) {
  if (count == 0) return {};
  const std::vector<vk::DescriptorSetLayout> layouts(count, *layout);
  vk::raii::DescriptorSets sets(device_, vk::DescriptorSetAllocateInfo(*pool_, layouts));
  std::vector<vk::DescriptorSet> handles;
  for (vk::raii::DescriptorSet& set : sets) handles.push_back(set.release());  // the pool owns them
  return handles;
}

}  // namespace lucent
