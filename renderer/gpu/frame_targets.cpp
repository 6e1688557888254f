#include "gpu/frame_targets.h"

#include "gpu/gpu_types.h"
#include "gpu/image_transition.h"

namespace lucent {

FrameTargets::FrameTargets(const VulkanContext& vulkan, const vk::raii::RenderPass& gbufferPass, const vk::raii::RenderPass& forwardPass,
                           const FrameShape& s)
    : shape(s) {
  using U = vk::ImageUsageFlagBits;
  const auto depthAspect = vk::ImageAspectFlagBits::eDepth;
  const vk::ImageUsageFlags copied = s.blended ? U::eTransferSrc : vk::ImageUsageFlags{};  // into forwardDepth
  depth = vulkan.createImage(s.internal, kDepthFormat, U::eDepthStencilAttachment | U::eSampled | copied, 1, depthAspect);
  if (s.blended) forwardDepth = vulkan.createImage(s.internal, kDepthFormat, U::eDepthStencilAttachment | U::eTransferDst, 1, depthAspect);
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
    const std::array forwardViews = {*radiance.view, *forwardDepth.view};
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

void FrameTargets::recordForwardDepth(const vk::raii::CommandBuffer& cmd) const {
  using A = vk::AccessFlagBits;
  using L = vk::ImageLayout;
  using S = vk::PipelineStageFlagBits;
  const auto aspect = vk::ImageAspectFlagBits::eDepth;
  // The G-buffer's depth as drawn (by this frame or a kept one), and its copy once the last
  // frame's forward pass is done with it.
  const std::array toCopy = {imageTransition(depth, L::eShaderReadOnlyOptimal, L::eTransferSrcOptimal, A::eDepthStencilAttachmentWrite,
                                             A::eTransferRead, 0, 1, aspect),
                             imageTransition(forwardDepth, L::eUndefined, L::eTransferDstOptimal, A::eDepthStencilAttachmentWrite,
                                             A::eTransferWrite, 0, 1, aspect)};
  cmd.pipelineBarrier(S::eEarlyFragmentTests | S::eLateFragmentTests | S::eComputeShader, S::eTransfer, {}, {}, {}, toCopy);
  const vk::ImageSubresourceLayers layers(aspect, 0, 0, 1);
  cmd.copyImage(*depth.image, L::eTransferSrcOptimal, *forwardDepth.image, L::eTransferDstOptimal,
                vk::ImageCopy(layers, {0, 0, 0}, layers, {0, 0, 0}, vk::Extent3D(shape.internal, 1)));
  // Back where the lighting pass samples it: a later frame may re-shade this G-buffer.
  const auto back =
      imageTransition(depth, L::eTransferSrcOptimal, L::eShaderReadOnlyOptimal, A::eTransferRead, A::eShaderRead, 0, 1, aspect);
  cmd.pipelineBarrier(S::eTransfer, S::eComputeShader, {}, {}, {}, back);
}

}  // namespace lucent
