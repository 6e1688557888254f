#pragma once
// PostPass: a compute pass from one image of the frame to the output pixel: the SSAA resolve
// (resolve.comp, a box filter of 4 samples) or FXAA (fxaa.comp). Each reads what the pass
// before it wrote.
#include <map>

#include <vulkan/vulkan_raii.hpp>

#include "gpu/frame_descriptors.h"
#include "gpu/gpu_types.h"
#include "gpu/vulkan_context.h"

namespace lucent {

class PostPass {
 public:
  enum class Filter { SsaaResolve, Fxaa };

  PostPass(const vk::raii::Device& device, Filter filter);

  // FXAA also reads `input` bilinearly, through `linearSampler`.
  vk::DescriptorSet bind(FrameDescriptors& descriptors, const Image& input, const Image& output,
                         const vk::raii::Sampler& linearSampler) const;
  void record(const vk::raii::CommandBuffer& cmd, vk::DescriptorSet set, int tonemap, const gpu::OutputConstants& output,
              vk::Extent2D extent);

 private:
  const vk::raii::Pipeline& pipeline(int tonemap);

  const vk::raii::Device& device_;
  Filter filter_;
  vk::raii::DescriptorSetLayout setLayout_{nullptr};
  vk::raii::PipelineLayout layout_{nullptr};
  vk::raii::ShaderModule shader_{nullptr};
  std::map<int, vk::raii::Pipeline> pipelines_;  // by TONEMAP_*
};

}  // namespace lucent
