#pragma once
// The compute passes' grid: one WORKGROUP_SIZE x WORKGROUP_SIZE workgroup per tile of `extent`.
#include <vulkan/vulkan_raii.hpp>

#include "gpu/gpu_types.h"

namespace lucent {

inline void dispatchOver(const vk::raii::CommandBuffer& cmd, vk::Extent2D extent) {
  const uint32_t size = gpu::WORKGROUP_SIZE;
  cmd.dispatch((extent.width + size - 1) / size, (extent.height + size - 1) / size, 1);
}

}  // namespace lucent
