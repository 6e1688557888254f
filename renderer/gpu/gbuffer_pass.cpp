#include "gpu/gbuffer_pass.h"

#include <optional>

#include "gpu/model_pipeline.h"
#include "gpu/shader_stage.h"
#include "shaders/gbuffer_frag.h"
#include "shaders/gbuffer_vert.h"

namespace lucent {
namespace {

// Every pipeline has kGbufferTargets colour outputs: a layer the frame lacks is
// VK_ATTACHMENT_UNUSED, its writes discarded (gbuffer.frag makes none).
vk::raii::RenderPass gbufferRenderPass(const vk::raii::Device& device, const GbufferFormats& formats, uint32_t layers) {
  std::vector<vk::AttachmentDescription> attachments;
  std::vector<vk::AttachmentReference> colorRefs;
  for (uint32_t i = 0; i < kGbufferTargets; ++i) {
    if (!hasGbufferTarget(layers, i)) {
      colorRefs.emplace_back(VK_ATTACHMENT_UNUSED, vk::ImageLayout::eUndefined);
      continue;
    }
    colorRefs.emplace_back(static_cast<uint32_t>(attachments.size()), vk::ImageLayout::eColorAttachmentOptimal);
    attachments.emplace_back(vk::AttachmentDescriptionFlags{}, formats[i], vk::SampleCountFlagBits::e1, vk::AttachmentLoadOp::eClear,
                             vk::AttachmentStoreOp::eStore, vk::AttachmentLoadOp::eDontCare, vk::AttachmentStoreOp::eDontCare,
                             vk::ImageLayout::eUndefined,
                             vk::ImageLayout::eGeneral);  // the lighting pass loads them as storage images
  }
  vk::AttachmentReference depthRef(static_cast<uint32_t>(attachments.size()), vk::ImageLayout::eDepthStencilAttachmentOptimal);
  attachments.emplace_back(vk::AttachmentDescriptionFlags{}, kDepthFormat, vk::SampleCountFlagBits::e1, vk::AttachmentLoadOp::eClear,
                           vk::AttachmentStoreOp::eStore, vk::AttachmentLoadOp::eDontCare, vk::AttachmentStoreOp::eDontCare,
                           vk::ImageLayout::eUndefined, vk::ImageLayout::eShaderReadOnlyOptimal);
  vk::SubpassDescription subpass({}, vk::PipelineBindPoint::eGraphics, {}, colorRefs, {}, &depthRef);
  // The lighting pass reads every target.
  vk::SubpassDependency toLighting(
      0, VK_SUBPASS_EXTERNAL, vk::PipelineStageFlagBits::eColorAttachmentOutput | vk::PipelineStageFlagBits::eLateFragmentTests,
      vk::PipelineStageFlagBits::eComputeShader,
      vk::AccessFlagBits::eColorAttachmentWrite | vk::AccessFlagBits::eDepthStencilAttachmentWrite, vk::AccessFlagBits::eShaderRead);
  return vk::raii::RenderPass(device, vk::RenderPassCreateInfo({}, attachments, subpass, toLighting));
}

}  // namespace

GbufferPass::GbufferPass(const vk::raii::Device& device) : device_(device) {
  using T = vk::DescriptorType;
  const auto stages = vk::ShaderStageFlagBits::eVertex | vk::ShaderStageFlagBits::eFragment;
  const std::array frameBindings = {layoutBinding(gpu::BINDING_FRAME, T::eUniformBuffer, stages),
                                    layoutBinding(gpu::BINDING_MATERIALS, T::eStorageBuffer, stages)};
  frameSetLayout_ = vk::raii::DescriptorSetLayout(device, vk::DescriptorSetLayoutCreateInfo({}, frameBindings));
  const auto textures =
      layoutBinding(gpu::BINDING_SLOT_TEXTURES, T::eCombinedImageSampler, vk::ShaderStageFlagBits::eFragment, gpu::SLOT_COUNT);
  materialSetLayout_ = vk::raii::DescriptorSetLayout(device, vk::DescriptorSetLayoutCreateInfo({}, textures));
  static_assert(gpu::MATERIAL_SET == 1);
  const std::array setLayouts = {*frameSetLayout_, *materialSetLayout_};
  const vk::PushConstantRange draw(vk::ShaderStageFlagBits::eFragment, 0, sizeof(gpu::DrawConstants));
  layout_ = vk::raii::PipelineLayout(device, vk::PipelineLayoutCreateInfo({}, setLayouts, draw));
  vertexShader_ = shaderModule(device, gbuffer_vert);
  fragmentShader_ = shaderModule(device, gbuffer_frag);
}

const vk::raii::RenderPass& GbufferPass::renderPass(const FrameShape& shape) {
  const auto key = std::make_pair(shape.precision, shape.layers);
  if (auto it = renderPasses_.find(key); it != renderPasses_.end()) return it->second;
  return renderPasses_.emplace(key, gbufferRenderPass(device_, gbufferFormats(shape.precision), shape.layers)).first->second;
}

GbufferPass::Sets GbufferPass::bind(FrameDescriptors& descriptors, const FrameBuffers& buffers,
                                    const std::vector<vk::DescriptorImageInfo>& textures) const {
  const uint32_t materialCount = static_cast<uint32_t>(textures.size() / gpu::SLOT_COUNT);
  Sets sets{descriptors.allocate(frameSetLayout_), descriptors.allocate(materialSetLayout_, materialCount)};
  const vk::DescriptorBufferInfo frame(*buffers.frame.buffer, 0, sizeof(gpu::FrameData));
  const vk::DescriptorBufferInfo materials(*buffers.materials.buffer, 0, VK_WHOLE_SIZE);
  using T = vk::DescriptorType;
  std::vector<vk::WriteDescriptorSet> writes = {{sets.frame, gpu::BINDING_FRAME, 0, T::eUniformBuffer, {}, frame},
                                                {sets.frame, gpu::BINDING_MATERIALS, 0, T::eStorageBuffer, {}, materials}};
  for (uint32_t m = 0; m < materialCount; ++m)
    writes.push_back({sets.materials[m], gpu::BINDING_SLOT_TEXTURES, 0, T::eCombinedImageSampler,
                      vk::ArrayProxyNoTemporaries<const vk::DescriptorImageInfo>(gpu::SLOT_COUNT, &textures[m * gpu::SLOT_COUNT])});
  device_.updateDescriptorSets(writes, {});
  return sets;
}

GbufferPass::Variant GbufferPass::variantOf(const Primitive& p, const gpu::MaterialData& m, bool surface) {
  bool textured = false;
  for (const gpu::TextureSlot& slot : m.slots) textured = textured || slot.indexTexCoord.x >= 0;
  // The base's normal map, the clear coat's and the anisotropy's direction (N0) all read the same
  // tangent frame. A point or a line has no surface to map.
  const bool tangentFrame = surface && (m.slots[gpu::SLOT_NORMAL].indexTexCoord.x >= 0 ||
                                        m.slots[gpu::SLOT_CLEARCOAT_NORMAL].indexTexCoord.x >= 0 || m.anisotropic());
  return {textured, p.hasColor, m.thicknessMode == gpu::THICKNESS_VERTEX, tangentFrame && p.hasTangents, tangentFrame && !p.hasTangents};
}

const vk::raii::Pipeline& GbufferPass::pipeline(const FrameShape& shape, const Variant& v, vk::PrimitiveTopology topology) {
  const auto key = std::make_tuple(shape.precision, shape.layers, v, topology);
  if (auto it = pipelines_.find(key); it != pipelines_.end()) return it->second;
  const Specialization specialization = {v.textured,
                                         v.vertexColor,
                                         v.vertexThickness,
                                         v.meshTangents,
                                         v.derivativeFrame,
                                         layerTarget(shape.layers, gpu::GBUFFER_LAYER_SPECULAR),
                                         layerTarget(shape.layers, gpu::GBUFFER_LAYER_CLEARCOAT),
                                         layerTarget(shape.layers, gpu::GBUFFER_LAYER_SHEEN),
                                         topology == vk::PrimitiveTopology::ePointList,
                                         layerTarget(shape.layers, gpu::GBUFFER_LAYER_IRIDESCENCE),
                                         layerTarget(shape.layers, gpu::GBUFFER_LAYER_ANISOTROPY)};
  const vk::SpecializationInfo spec = specialization.info();
  // Reversed Z: nearer is greater.
  vk::PipelineDepthStencilStateCreateInfo depth({}, true, true, vk::CompareOp::eGreater);
  std::vector<vk::PipelineColorBlendAttachmentState> blends(kGbufferTargets);
  for (auto& b : blends)
    b.colorWriteMask =
        vk::ColorComponentFlagBits::eR | vk::ColorComponentFlagBits::eG | vk::ColorComponentFlagBits::eB | vk::ColorComponentFlagBits::eA;
  vk::PipelineColorBlendStateCreateInfo blend({}, false, vk::LogicOp::eCopy, blends);
  const ModelPipelineStages stages{vertexShader_, &fragmentShader_, &spec, false, topology};
  return pipelines_.emplace(key, modelPipeline(device_, layout_, renderPass(shape), stages, depth, blend)).first->second;
}

void GbufferPass::record(const vk::raii::CommandBuffer& cmd, const FrameTargets& targets, const GpuScene& gpu,
                         const std::vector<gpu::MaterialData>& materials, const Sets& sets, const std::vector<bool>& blended,
                         float lineWidth) {
  const vk::Extent2D extent = targets.shape.internal;
  // One clear value an attachment: the colour targets the frame has, then the depth.
  std::vector<vk::ClearValue> clears;
  for (uint32_t i = 0; i < kGbufferTargets; ++i)
    if (hasGbufferTarget(targets.shape.layers, i)) clears.emplace_back(vk::ClearColorValue(std::array<float, 4>{0, 0, 0, 0}));
  clears.emplace_back(vk::ClearDepthStencilValue(0.0f, 0));  // reversed Z: 0 is infinitely far
  cmd.beginRenderPass(vk::RenderPassBeginInfo(*renderPass(targets.shape), *targets.framebuffer, vk::Rect2D({0, 0}, extent), clears),
                      vk::SubpassContents::eInline);
  // Negative height: y up in NDC, as in glTF and the projection matrices.
  cmd.setViewport(0, vk::Viewport(0, float(extent.height), float(extent.width), -float(extent.height), 0, 1));
  cmd.setScissor(0, vk::Rect2D({0, 0}, extent));
  cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *layout_, 0, sets.frame, {});
  gpu.bindTriangles(cmd);
  recordDraws(cmd, targets.shape, gpu.model().primitives, materials, sets, &blended, vk::PrimitiveTopology::eTriangleList);
  const PointsAndLines& pointsAndLines = gpu.model().pointsAndLines;
  if (!pointsAndLines.empty()) {
    gpu.bindPointsAndLines(cmd);
    recordDraws(cmd, targets.shape, pointsAndLines.points, materials, sets, nullptr, vk::PrimitiveTopology::ePointList);
    recordDraws(cmd, targets.shape, pointsAndLines.lines, materials, sets, nullptr, vk::PrimitiveTopology::eLineList, lineWidth);
  }
  cmd.endRenderPass();
}

void GbufferPass::recordDraws(const vk::raii::CommandBuffer& cmd, const FrameShape& shape, const std::vector<Primitive>& primitives,
                              const std::vector<gpu::MaterialData>& materials, const Sets& sets, const std::vector<bool>* blended,
                              vk::PrimitiveTopology topology, float lineWidth) {
  std::optional<Variant> bound;
  for (size_t i = 0; i < primitives.size(); ++i) {
    if (blended && (*blended)[i]) continue;  // the forward pass's
    const Primitive& p = primitives[i];
    const gpu::MaterialData& m = materials[p.material];
    const Variant variant = variantOf(p, m, topology == vk::PrimitiveTopology::eTriangleList);
    if (variant != bound) {
      cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, *pipeline(shape, variant, topology));
      if (topology == vk::PrimitiveTopology::eLineList) cmd.setLineWidth(lineWidth);
      bound = variant;
    }
    cmd.setCullMode(m.doubleSided ? vk::CullModeFlagBits::eNone : vk::CullModeFlagBits::eBack);
    cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *layout_, gpu::MATERIAL_SET, sets.materials[p.material], {});
    cmd.pushConstants<gpu::DrawConstants>(*layout_, vk::ShaderStageFlagBits::eFragment, 0, gpu::DrawConstants{p.material});
    cmd.drawIndexed(p.indexCount, p.instanceCount, p.firstIndex, 0, p.firstInstance);
  }
}

}  // namespace lucent
