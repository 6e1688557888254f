#include "gpu/frame_targets.h"

#include "gpu/gpu_types.h"
#include "gpu/image_transition.h"

namespace lucent {

FrameTargets::FrameTargets(const VulkanContext& vulkan, const vk::raii::RenderPass& gbufferPass, const vk::raii::RenderPass& forwardPass,
                           const FrameShape& s)
    : shape(s) {
  using U = vk::ImageUsageFlagBits;
  depth = vulkan.createImage(s.internal, kDepthFormat, U::eDepthStencilAttachment | U::eSampled, 1, vk::ImageAspectFlagBits::eDepth);
  for (uint32_t i = 0; i < kGbufferTargets; ++i)
    if (hasGbufferTarget(s.layers, i))
      gbuffer[i] = vulkan.createImage(s.internal, gbufferFormats(s.precision)[i], U::eColorAttachment | U::eStorage);
  if (s.resolve()) radiance = vulkan.createImage(s.internal, kHdrFormat, U::eStorage | U::eColorAttachment);
  if (s.fxaa) resolved = vulkan.createImage(s.output, kHdrFormat, U::eStorage | U::eSampled);
  final = vulkan.createImage(s.output, kHdrFormat, U::eStorage | U::eTransferSrc);
  // limits.md's bytes a pixel: 16 an AOV asked for (and 16 more to read it back), none for the others.
  for (int i = 0; i < gpu::AOV_COUNT; ++i)
    aovImages[i] = vulkan.createImage(s.writes(i) ? s.internal : vk::Extent2D(1, 1), kHdrFormat, U::eStorage | U::eTransferSrc);

  std::vector<vk::ImageView> views;
  for (uint32_t i = 0; i < kGbufferTargets; ++i)
    if (hasGbufferTarget(s.layers, i)) views.push_back(*gbuffer[i].view);
  views.push_back(*depth.view);
  framebuffer =
      vk::raii::Framebuffer(vulkan.device(), vk::FramebufferCreateInfo({}, *gbufferPass, views, s.internal.width, s.internal.height, 1));
  if (s.blended) {
    const std::array forwardViews = {*radiance.view, *depth.view};
    forwardFramebuffer = vk::raii::Framebuffer(
        vulkan.device(), vk::FramebufferCreateInfo({}, *forwardPass, forwardViews, s.internal.width, s.internal.height, 1));
  }

  const size_t texel = 16;  // kHdrFormat
  finalReadback = vulkan.createBuffer(size_t(s.output.width) * s.output.height * texel, vk::BufferUsageFlagBits::eTransferDst);
  for (int i = 0; i < gpu::AOV_COUNT; ++i)
    if (s.writes(i))
      aovReadback[i] = vulkan.createBuffer(size_t(s.internal.width) * s.internal.height * texel, vk::BufferUsageFlagBits::eTransferDst);
}

void FrameTargets::recordToGeneral(const vk::raii::CommandBuffer& cmd) const {
  std::vector<vk::ImageMemoryBarrier> barriers;
  auto toGeneral = [&](const Image& image) {
    barriers.push_back(
        imageTransition(image, vk::ImageLayout::eUndefined, vk::ImageLayout::eGeneral, {}, vk::AccessFlagBits::eShaderWrite));
  };
  if (shape.resolve()) toGeneral(radiance);
  if (shape.fxaa) toGeneral(resolved);
  toGeneral(final);
  for (const Image& a : aovImages) toGeneral(a);
  cmd.pipelineBarrier(vk::PipelineStageFlagBits::eTopOfPipe | vk::PipelineStageFlagBits::eTransfer,
                      vk::PipelineStageFlagBits::eComputeShader, {}, {}, {}, barriers);
}

}  // namespace lucent
