#include "gpu/lighting_pass.h"

#include <vector>

#include "gpu/compute_dispatch.h"
#include "gpu/shader_stage.h"
#include "shaders/lighting_comp.h"
#include "shaders/lighting_float_gbuffer_comp.h"

namespace lucent {

LightingPass::LightingPass(const vk::raii::Device& device) : device_(device) {
  using T = vk::DescriptorType;
  const auto compute = vk::ShaderStageFlagBits::eCompute;
  std::vector<vk::DescriptorSetLayoutBinding> bindings = {
      layoutBinding(gpu::BINDING_FRAME, T::eUniformBuffer, compute), layoutBinding(gpu::BINDING_MATERIALS, T::eStorageBuffer, compute),
      layoutBinding(gpu::BINDING_LIGHTS, T::eStorageBuffer, compute), layoutBinding(gpu::BINDING_DEPTH, T::eCombinedImageSampler, compute)};
  for (int g = 0; g < 4; ++g) bindings.push_back(layoutBinding(gpu::BINDING_GBUFFER + g, T::eStorageImage, compute));
  bindings.push_back(layoutBinding(gpu::BINDING_GBUFFER_LAYERS, T::eStorageImage, compute, gpu::GBUFFER_LAYER_TARGETS));
  bindings.push_back(layoutBinding(gpu::BINDING_LIT, T::eStorageImage, compute));
  bindings.push_back(layoutBinding(gpu::BINDING_AOVS, T::eStorageImage, compute, gpu::AOV_COUNT));
  bindings.push_back(layoutBinding(gpu::BINDING_COUNTERS, T::eStorageBuffer, compute));
  bindings.push_back(layoutBinding(gpu::BINDING_ENVIRONMENT, T::eCombinedImageSampler, compute));
  bindings.push_back(layoutBinding(gpu::BINDING_BRDF_LUT, T::eCombinedImageSampler, compute));
  bindings.push_back(layoutBinding(gpu::BINDING_SHADOW_MAPS, T::eCombinedImageSampler, compute));
  bindings.push_back(layoutBinding(gpu::BINDING_SHADOW_VIEWS, T::eStorageBuffer, compute));
  setLayout_ = vk::raii::DescriptorSetLayout(device, vk::DescriptorSetLayoutCreateInfo({}, bindings));
  const vk::PushConstantRange output(compute, 0, sizeof(gpu::OutputConstants));
  layout_ = vk::raii::PipelineLayout(device, vk::PipelineLayoutCreateInfo({}, *setLayout_, output));
  shaders_[static_cast<size_t>(GbufferPrecision::Display)] = shaderModule(device, lighting_comp);
  shaders_[static_cast<size_t>(GbufferPrecision::Float)] = shaderModule(device, lighting_float_gbuffer_comp);
}

vk::DescriptorSet LightingPass::bind(FrameDescriptors& descriptors, const FrameBuffers& buffers, const FrameTargets& t,
                                     const vk::raii::Sampler& depthSampler, const EnvironmentTextures& environment,
                                     const ShadowBindings& shadows) const {
  const vk::DescriptorSet set = descriptors.allocate(setLayout_);
  const vk::DescriptorBufferInfo frame(*buffers.frame.buffer, 0, sizeof(gpu::FrameData));
  const vk::DescriptorBufferInfo materials(*buffers.materials.buffer, 0, VK_WHOLE_SIZE);
  const vk::DescriptorBufferInfo lights(*buffers.lights.buffer, 0, VK_WHOLE_SIZE);
  const vk::DescriptorBufferInfo counters(*buffers.counters.buffer, 0, VK_WHOLE_SIZE);
  const vk::DescriptorBufferInfo shadowViews(*shadows.views.buffer, 0, VK_WHOLE_SIZE);
  const vk::DescriptorImageInfo depth(*depthSampler, *t.depth.view, vk::ImageLayout::eShaderReadOnlyOptimal);
  auto storage = [](const Image& image) { return vk::DescriptorImageInfo(nullptr, *image.view, vk::ImageLayout::eGeneral); };
  // The G-buffer and the lit image are consecutive bindings, written as one array.
  static_assert(gpu::BINDING_LIT == gpu::BINDING_GBUFFER + 4);
  const std::array gbufferAndLit = {storage(t.gbuffer[0]), storage(t.gbuffer[1]), storage(t.gbuffer[2]), storage(t.gbuffer[3]),
                                    storage(t.lit())};
  // gb0, of the same format, stands in for a layer the frame lacks, which its variant never reads.
  std::vector<vk::DescriptorImageInfo> layers;
  for (uint32_t i = kBaseGbufferTargets; i < kGbufferTargets; ++i)
    layers.push_back(storage(t.gbuffer[hasGbufferTarget(t.shape.layers, i) ? i : 0]));
  // An AOV not asked for is a 1x1 placeholder the shader never writes.
  std::vector<vk::DescriptorImageInfo> aovs;
  for (const Image& aov : t.aovImages) aovs.push_back(storage(aov));
  using T = vk::DescriptorType;
  const std::vector<vk::WriteDescriptorSet> writes = {
      {set, gpu::BINDING_FRAME, 0, T::eUniformBuffer, {}, frame},
      {set, gpu::BINDING_MATERIALS, 0, T::eStorageBuffer, {}, materials},
      {set, gpu::BINDING_LIGHTS, 0, T::eStorageBuffer, {}, lights},
      {set, gpu::BINDING_DEPTH, 0, T::eCombinedImageSampler, depth},
      {set, gpu::BINDING_GBUFFER, 0, T::eStorageImage, gbufferAndLit},
      {set, gpu::BINDING_GBUFFER_LAYERS, 0, T::eStorageImage, layers},
      {set, gpu::BINDING_AOVS, 0, T::eStorageImage, aovs},
      {set, gpu::BINDING_COUNTERS, 0, T::eStorageBuffer, {}, counters},
      {set, gpu::BINDING_ENVIRONMENT, 0, T::eCombinedImageSampler, environment.specular},
      {set, gpu::BINDING_BRDF_LUT, 0, T::eCombinedImageSampler, environment.brdfLut},
      {set, gpu::BINDING_SHADOW_MAPS, 0, T::eCombinedImageSampler, shadows.maps},
      {set, gpu::BINDING_SHADOW_VIEWS, 0, T::eStorageBuffer, {}, shadowViews},
  };
  device_.updateDescriptorSets(writes, {});
  return set;
}

const vk::raii::Pipeline& LightingPass::pipeline(const Variant& v) {
  if (auto it = pipelines_.find(v); it != pipelines_.end()) return it->second;
  const Specialization specialization = {v.lights,
                                         v.translucency,
                                         v.aovs,
                                         v.tonemap,
                                         v.output,
                                         v.environment,
                                         v.layer,
                                         v.shadowFilter,
                                         layerTarget(v.layers, gpu::GBUFFER_LAYER_SPECULAR),
                                         layerTarget(v.layers, gpu::GBUFFER_LAYER_CLEARCOAT),
                                         layerTarget(v.layers, gpu::GBUFFER_LAYER_SHEEN),
                                         layerTarget(v.layers, gpu::GBUFFER_LAYER_IRIDESCENCE),
                                         layerTarget(v.layers, gpu::GBUFFER_LAYER_ANISOTROPY)};
  const vk::SpecializationInfo spec = specialization.info();
  vk::ComputePipelineCreateInfo info(
      {},
      vk::PipelineShaderStageCreateInfo({}, vk::ShaderStageFlagBits::eCompute, *shaders_[static_cast<size_t>(v.precision)], "main", &spec),
      *layout_);
  return pipelines_.emplace(v, vk::raii::Pipeline(device_, nullptr, info)).first->second;
}

void LightingPass::record(const vk::raii::CommandBuffer& cmd, vk::DescriptorSet set, const Variant& variant,
                          const gpu::OutputConstants& output, vk::Extent2D extent) {
  cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *pipeline(variant));
  cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *layout_, 0, set, {});
  cmd.pushConstants<gpu::OutputConstants>(*layout_, vk::ShaderStageFlagBits::eCompute, 0, output);
  dispatchOver(cmd, extent);
}

}  // namespace lucent
