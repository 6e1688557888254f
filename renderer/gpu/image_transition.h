#pragma once
// The one image layout transition every pass and upload uses.
#include <vulkan/vulkan_raii.hpp>

#include "gpu/vulkan_context.h"

namespace lucent {

// A barrier moving mip levels [firstMip, firstMip + mipCount) of an image (a colour one unless
// `aspect` says otherwise) from one layout to another; `from` eUndefined discards what it held.
inline vk::ImageMemoryBarrier imageTransition(const Image& image, vk::ImageLayout from, vk::ImageLayout to, vk::AccessFlags srcAccess,
                                              vk::AccessFlags dstAccess, uint32_t firstMip = 0, uint32_t mipCount = 1,
                                              vk::ImageAspectFlags aspect = vk::ImageAspectFlagBits::eColor) {
  return vk::ImageMemoryBarrier(srcAccess, dstAccess, from, to, VK_QUEUE_FAMILY_IGNORED, VK_QUEUE_FAMILY_IGNORED, *image.image,
                                vk::ImageSubresourceRange(aspect, firstMip, mipCount, 0, 1));
}

}  // namespace lucent
