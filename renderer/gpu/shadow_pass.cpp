#include "gpu/shadow_pass.h"

#include <optional>

#include "gpu/frame_targets.h"
#include "gpu/model_pipeline.h"
#include "gpu/shader_stage.h"
#include "shaders/gbuffer_shadow_caster_vert.h"
#include "shaders/shadow_frag.h"
#include "shaders/shadow_vert.h"

namespace lucent {
namespace {

// Reversed Z: a bias towards 0 moves a caster away from the light. The slope term, in units
// of the caster's depth change across a texel, keeps surfaces at a grazing angle to the light
// off their own texels; the normal offset of shadows.glsl (S3) does the rest.
constexpr DepthBias kCasterBias{-1.0f, -1.5f};

// Offset 16 in the push constants: the masked casters' Draw constants come first.
constexpr uint32_t kViewProjectionOffset = 16;
static_assert(sizeof(gpu::DrawConstants) <= kViewProjectionOffset);

// A single-sided surface casts only where the light sees its front, as the camera sees it only
// from the front: a face culled for the camera (a glTF test's hidden quad) casts no shadow from
// nothing. A closed mesh's nearest faces to the light are its front faces either way.
vk::CullModeFlags castingFaces(const gpu::MaterialData& m) {
  return m.doubleSided ? vk::CullModeFlagBits::eNone : vk::CullModeFlagBits::eBack;
}

vk::raii::RenderPass shadowRenderPass(const vk::raii::Device& device) {
  using L = vk::ImageLayout;
  const vk::AttachmentDescription depth({}, kDepthFormat, vk::SampleCountFlagBits::e1, vk::AttachmentLoadOp::eClear,
                                        vk::AttachmentStoreOp::eStore, vk::AttachmentLoadOp::eDontCare, vk::AttachmentStoreOp::eDontCare,
                                        L::eUndefined, L::eShaderReadOnlyOptimal);
  const vk::AttachmentReference depthRef(0, L::eDepthStencilAttachmentOptimal);
  // Set by name: ({}, eGraphics, {}, {}, {}, &depthRef) would pick the constructor of counts and
  // pointers, making &depthRef the (zero) colour attachments and leaving the subpass no depth.
  vk::SubpassDescription subpass;
  subpass.setPipelineBindPoint(vk::PipelineBindPoint::eGraphics).setPDepthStencilAttachment(&depthRef);
  using S = vk::PipelineStageFlagBits;
  using A = vk::AccessFlagBits;
  const auto readers = S::eComputeShader | S::eFragmentShader;
  const auto tests = S::eEarlyFragmentTests | S::eLateFragmentTests;
  const std::array dependencies = {
      // After the last frame's passes read the maps.
      vk::SubpassDependency(VK_SUBPASS_EXTERNAL, 0, readers, tests, A::eShaderRead,
                            A::eDepthStencilAttachmentRead | A::eDepthStencilAttachmentWrite),
      // Before the lighting and forward passes read them.
      vk::SubpassDependency(0, VK_SUBPASS_EXTERNAL, tests, readers, A::eDepthStencilAttachmentWrite, A::eShaderRead)};
  return vk::raii::RenderPass(device, vk::RenderPassCreateInfo({}, depth, subpass, dependencies));
}

// The maps are gathered and compared in the shader (shadows.glsl says why); past a map's edge
// the border, depth 0 (infinitely far), is lit.
vk::raii::Sampler gatherSampler(const vk::raii::Device& device) {
  vk::SamplerCreateInfo info({}, vk::Filter::eNearest, vk::Filter::eNearest, vk::SamplerMipmapMode::eNearest,
                             vk::SamplerAddressMode::eClampToBorder, vk::SamplerAddressMode::eClampToBorder,
                             vk::SamplerAddressMode::eClampToBorder, 0, false, 1, false, vk::CompareOp::eNever, 0, 0,
                             vk::BorderColor::eFloatTransparentBlack);
  return vk::raii::Sampler(device, info);
}

}  // namespace

ShadowMaps::ShadowMaps(const VulkanContext& vulkan, const vk::raii::RenderPass& pass, uint32_t size, uint32_t count)
    : resolution(size), layers(count) {
  using U = vk::ImageUsageFlagBits;
  // An array view even of one layer: shadows.glsl samples a sampler2DArray.
  depth = vulkan.createImage({size, size}, kDepthFormat, U::eDepthStencilAttachment | U::eSampled, 1, vk::ImageAspectFlagBits::eDepth,
                             count, vk::ImageViewType::e2DArray);
  for (uint32_t layer = 0; layer < count; ++layer) {
    layerViews.emplace_back(vulkan.device(),
                            vk::ImageViewCreateInfo({}, *depth.image, vk::ImageViewType::e2D, kDepthFormat, {},
                                                    vk::ImageSubresourceRange(vk::ImageAspectFlagBits::eDepth, 0, 1, layer, 1)));
    framebuffers.emplace_back(vulkan.device(), vk::FramebufferCreateInfo({}, *pass, *layerViews.back(), size, size, 1));
  }
}

ShadowPass::ShadowPass(const VulkanContext& vulkan, const GbufferPass& gbuffer) : vulkan_(vulkan) {
  const vk::raii::Device& device = vulkan.device();
  const std::array setLayouts = {*gbuffer.frameSetLayout(), *gbuffer.materialSetLayout()};
  const std::array pushConstants = {vk::PushConstantRange(vk::ShaderStageFlagBits::eFragment, 0, sizeof(gpu::DrawConstants)),
                                    vk::PushConstantRange(vk::ShaderStageFlagBits::eVertex, kViewProjectionOffset, sizeof(glm::mat4))};
  layout_ = vk::raii::PipelineLayout(device, vk::PipelineLayoutCreateInfo({}, setLayouts, pushConstants));
  renderPass_ = shadowRenderPass(device);
  opaqueVertexShader_ = shaderModule(device, shadow_vert);
  maskedVertexShader_ = shaderModule(device, gbuffer_shadow_caster_vert);
  fragmentShader_ = shaderModule(device, shadow_frag);
  sampler_ = gatherSampler(device);
  // The placeholder is cleared once, so that it is in the layout the passes bind it in.
  placeholder_ = std::make_unique<ShadowMaps>(vulkan, renderPass_, 1, 1);
  vulkan.submitAndWait([&](const vk::raii::CommandBuffer& cmd) {
    const vk::ClearValue clear(vk::ClearDepthStencilValue(0.0f, 0));
    cmd.beginRenderPass(vk::RenderPassBeginInfo(*renderPass_, *placeholder_->framebuffers[0], vk::Rect2D({0, 0}, {1, 1}), clear),
                        vk::SubpassContents::eInline);
    cmd.endRenderPass();
  });
}

ShadowMaps& ShadowPass::maps(uint32_t resolution, uint32_t views) {
  if (!maps_ || maps_->resolution != resolution || maps_->layers != views) {
    maps_.reset();  // its memory first, then the new maps'
    maps_ = std::make_unique<ShadowMaps>(vulkan_, renderPass_, resolution, views);
  }
  return *maps_;
}

vk::DescriptorImageInfo ShadowPass::mapsInfo(const ShadowMaps* maps) const {
  return {*sampler_, *(maps ? maps : placeholder_.get())->depth.view, vk::ImageLayout::eShaderReadOnlyOptimal};
}

ShadowPass::Variant ShadowPass::variantOf(const Primitive& p, const gpu::MaterialData& m) {
  if (m.alphaCutoff < 0) return {false, false, false};
  return {true, GbufferPass::variantOf(p, m, true).textured, p.hasColor};
}

const vk::raii::Pipeline& ShadowPass::pipeline(const Variant& v) {
  if (auto it = pipelines_.find(v); it != pipelines_.end()) return it->second;
  // material_inputs.glsl's constants 0-4: shadow.frag reads the base colour alone.
  const Specialization specialization = {v.textured, v.vertexColor, false, false, false};
  const vk::SpecializationInfo spec = specialization.info();
  const ModelPipelineStages stages = v.masked ? ModelPipelineStages{maskedVertexShader_, &fragmentShader_, &spec}
                                              : ModelPipelineStages{opaqueVertexShader_, nullptr, nullptr, true};
  vk::PipelineDepthStencilStateCreateInfo depth({}, true, true, vk::CompareOp::eGreater);
  return pipelines_.emplace(v, modelPipeline(vulkan_.device(), layout_, renderPass_, stages, depth, {}, &kCasterBias)).first->second;
}

void ShadowPass::record(const vk::raii::CommandBuffer& cmd, const ShadowMaps& maps, const std::vector<ShadowView>& views,
                        const GpuScene& gpu, const std::vector<gpu::MaterialData>& materials, const GbufferPass::Sets& sets,
                        const std::vector<bool>& blended) {
  const vk::Extent2D extent(maps.resolution, maps.resolution);
  const vk::ClearValue clear(vk::ClearDepthStencilValue(0.0f, 0));  // reversed Z: 0 is infinitely far, lit
  const std::vector<Primitive>& primitives = gpu.model().primitives;
  for (size_t v = 0; v < views.size(); ++v) {
    cmd.beginRenderPass(vk::RenderPassBeginInfo(*renderPass_, *maps.framebuffers[v], vk::Rect2D({0, 0}, extent), clear),
                        vk::SubpassContents::eInline);
    // y up, as in the G-buffer pass, so that a face's winding means what it means there.
    cmd.setViewport(0, vk::Viewport(0, float(extent.height), float(extent.width), -float(extent.height), 0, 1));
    cmd.setScissor(0, vk::Rect2D({0, 0}, extent));
    cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *layout_, 0, sets.frame, {});
    gpu.bindTriangles(cmd);
    cmd.pushConstants<glm::mat4>(*layout_, vk::ShaderStageFlagBits::eVertex, kViewProjectionOffset, glm::mat4(views[v].viewProjection));
    std::optional<Variant> bound;
    for (size_t i = 0; i < primitives.size(); ++i) {
      const Primitive& p = primitives[i];
      if (blended[i]) continue;  // the forward pass's surfaces cast none
      const Variant variant = variantOf(p, materials[p.material]);
      if (variant != bound) {
        cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, *pipeline(variant));
        bound = variant;
      }
      cmd.setCullMode(castingFaces(materials[p.material]));
      if (variant.masked) {
        cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *layout_, gpu::MATERIAL_SET, sets.materials[p.material], {});
        cmd.pushConstants<gpu::DrawConstants>(*layout_, vk::ShaderStageFlagBits::eFragment, 0, gpu::DrawConstants{p.material});
      }
      cmd.drawIndexed(p.indexCount, p.instanceCount, p.firstIndex, 0, p.firstInstance);
    }
    cmd.endRenderPass();
  }
}

}  // namespace lucent
