#pragma once
// Read-back: the output image and the AOVs copied to host-visible buffers at the end of the
// frame, then unpacked into a RenderedImage.
#include <vulkan/vulkan_raii.hpp>

#include "gpu/frame_targets.h"
#include "image/rendered_image.h"
#include "scene/scene_description.h"

namespace lucent {

// Records the copies, and the barrier that makes them visible to the host.
void recordReadback(const vk::raii::CommandBuffer& cmd, const FrameTargets& targets);

// The output's pixels and the AOVs it asks for, at the output size: with SSAA each AOV is
// box-filtered as the beauty is, normals renormalised.
RenderedImage readBack(const FrameTargets& targets, const OutputDescription& output);

}  // namespace lucent
