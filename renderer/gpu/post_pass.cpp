#include "gpu/post_pass.h"

#include <vector>

#include "gpu/compute_dispatch.h"
#include "gpu/shader_stage.h"
#include "shaders/fxaa_comp.h"
#include "shaders/resolve_comp.h"

namespace lucent {

PostPass::PostPass(const vk::raii::Device& device, Filter filter) : device_(device), filter_(filter) {
  using T = vk::DescriptorType;
  const auto compute = vk::ShaderStageFlagBits::eCompute;
  std::vector<vk::DescriptorSetLayoutBinding> bindings = {layoutBinding(gpu::BINDING_POST_OUTPUT, T::eStorageImage, compute),
                                                          layoutBinding(gpu::BINDING_POST_INPUT, T::eStorageImage, compute)};
  if (filter == Filter::Fxaa) bindings.push_back(layoutBinding(gpu::BINDING_POST_FILTERED, T::eCombinedImageSampler, compute));
  setLayout_ = vk::raii::DescriptorSetLayout(device, vk::DescriptorSetLayoutCreateInfo({}, bindings));
  const vk::PushConstantRange output(compute, 0, sizeof(gpu::OutputConstants));
  layout_ = vk::raii::PipelineLayout(device, vk::PipelineLayoutCreateInfo({}, *setLayout_, output));
  shader_ = filter == Filter::Fxaa ? shaderModule(device, fxaa_comp) : shaderModule(device, resolve_comp);
}

vk::DescriptorSet PostPass::bind(FrameDescriptors& descriptors, const Image& input, const Image& output,
                                 const vk::raii::Sampler& linearSampler) const {
  const vk::DescriptorSet set = descriptors.allocate(setLayout_);
  const vk::DescriptorImageInfo outputInfo(nullptr, *output.view, vk::ImageLayout::eGeneral);
  const vk::DescriptorImageInfo inputInfo(nullptr, *input.view, vk::ImageLayout::eGeneral);
  const vk::DescriptorImageInfo filteredInfo(*linearSampler, *input.view, vk::ImageLayout::eGeneral);
  using T = vk::DescriptorType;
  std::vector<vk::WriteDescriptorSet> writes = {{set, gpu::BINDING_POST_OUTPUT, 0, T::eStorageImage, outputInfo},
                                                {set, gpu::BINDING_POST_INPUT, 0, T::eStorageImage, inputInfo}};
  if (filter_ == Filter::Fxaa) writes.push_back({set, gpu::BINDING_POST_FILTERED, 0, T::eCombinedImageSampler, filteredInfo});
  device_.updateDescriptorSets(writes, {});
  return set;
}

const vk::raii::Pipeline& PostPass::pipeline(const Variant& v) {
  if (auto it = pipelines_.find(v); it != pipelines_.end()) return it->second;
  const Specialization specialization = filter_ == Filter::Fxaa ? Specialization{v.tonemap} : Specialization{v.tonemap, v.scale, v.output};
  const vk::SpecializationInfo spec = specialization.info();
  vk::ComputePipelineCreateInfo info({}, vk::PipelineShaderStageCreateInfo({}, vk::ShaderStageFlagBits::eCompute, *shader_, "main", &spec),
                                     *layout_);
  return pipelines_.emplace(v, vk::raii::Pipeline(device_, nullptr, info)).first->second;
}

void PostPass::record(const vk::raii::CommandBuffer& cmd, vk::DescriptorSet set, const Variant& variant, const gpu::OutputConstants& output,
                      vk::Extent2D extent) {
  const vk::MemoryBarrier written(vk::AccessFlagBits::eShaderWrite, vk::AccessFlagBits::eShaderRead);
  cmd.pipelineBarrier(vk::PipelineStageFlagBits::eComputeShader, vk::PipelineStageFlagBits::eComputeShader, {}, written, {}, {});
  cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *pipeline(variant));
  cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *layout_, 0, set, {});
  cmd.pushConstants<gpu::OutputConstants>(*layout_, vk::ShaderStageFlagBits::eCompute, 0, output);
  dispatchOver(cmd, extent);
}

}  // namespace lucent
