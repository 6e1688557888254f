#include "gpu/forward_pass.h"

#include <algorithm>
#include <optional>
#include <tuple>

#include "gpu/model_pipeline.h"
#include "gpu/shader_stage.h"
#include "shaders/forward_frag.h"
#include "shaders/gbuffer_vert.h"

namespace lucent {
namespace {

// Over the lighting pass's radiance (GENERAL: a storage image before and after), depth-tested
// against a copy of the G-buffer's depth (FrameTargets::forwardDepth, TRANSFER_DST from the
// copy) and writing it.
vk::raii::RenderPass forwardRenderPass(const vk::raii::Device& device) {
  using L = vk::ImageLayout;
  const std::array attachments = {
      vk::AttachmentDescription({}, kHdrFormat, vk::SampleCountFlagBits::e1, vk::AttachmentLoadOp::eLoad, vk::AttachmentStoreOp::eStore,
                                vk::AttachmentLoadOp::eDontCare, vk::AttachmentStoreOp::eDontCare, L::eGeneral, L::eGeneral),
      vk::AttachmentDescription({}, kDepthFormat, vk::SampleCountFlagBits::e1, vk::AttachmentLoadOp::eLoad, vk::AttachmentStoreOp::eStore,
                                vk::AttachmentLoadOp::eDontCare, vk::AttachmentStoreOp::eDontCare, L::eTransferDstOptimal,
                                L::eDepthStencilAttachmentOptimal)};
  const vk::AttachmentReference color(0, L::eGeneral), depth(1, L::eDepthStencilAttachmentOptimal);
  const vk::SubpassDescription subpass({}, vk::PipelineBindPoint::eGraphics, {}, color, {}, &depth);
  using S = vk::PipelineStageFlagBits;
  using A = vk::AccessFlagBits;
  const std::array dependencies = {
      // After the lighting pass wrote the radiance and the depth was copied.
      vk::SubpassDependency(
          VK_SUBPASS_EXTERNAL, 0, S::eComputeShader | S::eTransfer,
          S::eColorAttachmentOutput | S::eEarlyFragmentTests | S::eLateFragmentTests, A::eShaderWrite | A::eTransferWrite,
          A::eColorAttachmentRead | A::eColorAttachmentWrite | A::eDepthStencilAttachmentRead | A::eDepthStencilAttachmentWrite),
      // Before the resolve reads it.
      vk::SubpassDependency(0, VK_SUBPASS_EXTERNAL, S::eColorAttachmentOutput | S::eLateFragmentTests, S::eComputeShader,
                            A::eColorAttachmentWrite | A::eDepthStencilAttachmentWrite, A::eShaderRead)};
  return vk::raii::RenderPass(device, vk::RenderPassCreateInfo({}, attachments, subpass, dependencies));
}

}  // namespace

ForwardPass::ForwardPass(const vk::raii::Device& device, const vk::raii::DescriptorSetLayout& materialSetLayout) : device_(device) {
  using T = vk::DescriptorType;
  const auto stages = vk::ShaderStageFlagBits::eVertex | vk::ShaderStageFlagBits::eFragment;
  const auto fragment = vk::ShaderStageFlagBits::eFragment;
  const std::array frameBindings = {layoutBinding(gpu::BINDING_FRAME, T::eUniformBuffer, stages),
                                    layoutBinding(gpu::BINDING_MATERIALS, T::eStorageBuffer, stages),
                                    layoutBinding(gpu::BINDING_LIGHTS, T::eStorageBuffer, fragment),
                                    layoutBinding(gpu::BINDING_ENVIRONMENT, T::eCombinedImageSampler, fragment),
                                    layoutBinding(gpu::BINDING_BRDF_LUT, T::eCombinedImageSampler, fragment),
                                    layoutBinding(gpu::BINDING_SHADOW_MAPS, T::eCombinedImageSampler, fragment),
                                    layoutBinding(gpu::BINDING_SHADOW_VIEWS, T::eStorageBuffer, fragment)};
  frameSetLayout_ = vk::raii::DescriptorSetLayout(device, vk::DescriptorSetLayoutCreateInfo({}, frameBindings));
  const std::array setLayouts = {*frameSetLayout_, *materialSetLayout};
  const vk::PushConstantRange draw(fragment, 0, sizeof(gpu::DrawConstants));
  layout_ = vk::raii::PipelineLayout(device, vk::PipelineLayoutCreateInfo({}, setLayouts, draw));
  renderPass_ = forwardRenderPass(device);
  vertexShader_ = shaderModule(device, gbuffer_vert);
  fragmentShader_ = shaderModule(device, forward_frag);
}

vk::DescriptorSet ForwardPass::bind(FrameDescriptors& descriptors, const FrameBuffers& buffers, const EnvironmentTextures& environment,
                                    const ShadowBindings& shadows) const {
  const vk::DescriptorSet set = descriptors.allocate(frameSetLayout_);
  const vk::DescriptorBufferInfo frame(*buffers.frame.buffer, 0, sizeof(gpu::FrameData));
  const vk::DescriptorBufferInfo materials(*buffers.materials.buffer, 0, VK_WHOLE_SIZE);
  const vk::DescriptorBufferInfo lights(*buffers.lights.buffer, 0, VK_WHOLE_SIZE);
  const vk::DescriptorBufferInfo shadowViews(*shadows.views.buffer, 0, VK_WHOLE_SIZE);
  using T = vk::DescriptorType;
  const std::vector<vk::WriteDescriptorSet> writes = {
      {set, gpu::BINDING_FRAME, 0, T::eUniformBuffer, {}, frame},
      {set, gpu::BINDING_MATERIALS, 0, T::eStorageBuffer, {}, materials},
      {set, gpu::BINDING_LIGHTS, 0, T::eStorageBuffer, {}, lights},
      {set, gpu::BINDING_ENVIRONMENT, 0, T::eCombinedImageSampler, environment.specular},
      {set, gpu::BINDING_BRDF_LUT, 0, T::eCombinedImageSampler, environment.brdfLut},
      {set, gpu::BINDING_SHADOW_MAPS, 0, T::eCombinedImageSampler, shadows.maps},
      {set, gpu::BINDING_SHADOW_VIEWS, 0, T::eStorageBuffer, {}, shadowViews},
  };
  device_.updateDescriptorSets(writes, {});
  return set;
}

const vk::raii::Pipeline& ForwardPass::pipeline(const Variant& v) {
  if (auto it = pipelines_.find(v); it != pipelines_.end()) return it->second;
  const GbufferPass::Variant& in = v.inputs;
  const Specialization specialization = {in.textured,        in.vertexColor, in.vertexThickness, in.meshTangents,
                                         in.derivativeFrame, v.lights,       v.environment,      v.shadowFilter};
  const vk::SpecializationInfo spec = specialization.info();
  // Reversed Z, tested against the opaque surfaces and written (as three.js does): a blended
  // model that overlaps itself shows its nearest layer, not its triangles in index order.
  vk::PipelineDepthStencilStateCreateInfo depth({}, true, true, vk::CompareOp::eGreater);
  // destination = radiance + destination x transmittance, per channel; coverage likewise.
  using B = vk::BlendFactor;
  vk::PipelineColorBlendAttachmentState blendState(
      true, B::eOne, B::eSrc1Color, vk::BlendOp::eAdd, B::eOne, B::eSrc1Alpha, vk::BlendOp::eAdd,
      vk::ColorComponentFlagBits::eR | vk::ColorComponentFlagBits::eG | vk::ColorComponentFlagBits::eB | vk::ColorComponentFlagBits::eA);
  vk::PipelineColorBlendStateCreateInfo blend({}, false, vk::LogicOp::eCopy, blendState);
  return pipelines_.emplace(v, modelPipeline(device_, layout_, renderPass_, {vertexShader_, &fragmentShader_, &spec}, depth, blend))
      .first->second;
}

void ForwardPass::record(const vk::raii::CommandBuffer& cmd, const FrameTargets& targets, const GpuScene& gpu,
                         const std::vector<gpu::MaterialData>& materials, const Frame& frame) {
  const Model& model = gpu.model();
  // Back to front: the farthest centre along the view first, each instance of a primitive
  // drawn in its place (by depth, then primitive, then instance).
  std::vector<std::tuple<float, size_t, uint32_t>> order;
  for (size_t i = 0; i < model.primitives.size(); ++i) {
    if (!(*frame.blended)[i]) continue;
    const Primitive& p = model.primitives[i];
    for (uint32_t k = p.firstInstance; k < p.firstInstance + p.instanceCount; ++k) {
      const glm::vec3 centre(model.instances[k].world * glm::vec4(gpu.primitiveCentres()[i], 1.0f));
      order.emplace_back(-glm::dot(centre - frame.eye, frame.forward), i, k);
    }
  }
  std::sort(order.begin(), order.end());

  const vk::Extent2D extent = targets.shape.internal;
  targets.recordForwardDepth(cmd);
  cmd.beginRenderPass(vk::RenderPassBeginInfo(*renderPass_, *targets.forwardFramebuffer, vk::Rect2D({0, 0}, extent)),
                      vk::SubpassContents::eInline);
  cmd.setViewport(0, vk::Viewport(0, float(extent.height), float(extent.width), -float(extent.height), 0, 1));
  cmd.setScissor(0, vk::Rect2D({0, 0}, extent));
  cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *layout_, 0, frame.set, {});
  gpu.bindTriangles(cmd);
  std::optional<Variant> bound;
  for (const auto& [depth, i, instance] : order) {
    const Primitive& p = model.primitives[i];
    const gpu::MaterialData& m = materials[p.material];
    const Variant variant{GbufferPass::variantOf(p, m, true), frame.lights, frame.environment, frame.shadowFilter};
    if (variant != bound) {
      cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, *pipeline(variant));
      bound = variant;
    }
    cmd.setCullMode(m.doubleSided ? vk::CullModeFlagBits::eNone : vk::CullModeFlagBits::eBack);
    cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *layout_, gpu::MATERIAL_SET, (*frame.materialSets)[p.material], {});
    cmd.pushConstants<gpu::DrawConstants>(*layout_, vk::ShaderStageFlagBits::eFragment, 0, gpu::DrawConstants{p.material, m.alphaBlend});
    cmd.drawIndexed(p.indexCount, 1, p.firstIndex, 0, instance);
  }
  cmd.endRenderPass();
}

}  // namespace lucent
