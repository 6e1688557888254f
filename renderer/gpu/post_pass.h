#pragma once
// PostPass: a compute pass from one image of the frame towards the output pixel: the resolve
// of radiance (resolve.comp: SSAA's box filter of 4 samples, or 1 after blended surfaces) or
// FXAA (fxaa.comp). Each reads what the pass before it wrote.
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
  // The specialisation constants; scale and output are the resolve's (resolve.comp).
  struct Variant {
    int tonemap;                     // TONEMAP_*
    int scale = 2;                   // samples a side: 2 for SSAA, 1 for blended surfaces alone
    int output = gpu::OUTPUT_FINAL;  // OUTPUT_DISPLAY when FXAA follows
    auto operator<=>(const Variant&) const = default;
  };
  void record(const vk::raii::CommandBuffer& cmd, vk::DescriptorSet set, const Variant& variant, const gpu::OutputConstants& output,
              vk::Extent2D extent);

 private:
  const vk::raii::Pipeline& pipeline(const Variant& variant);

  const vk::raii::Device& device_;
  Filter filter_;
  vk::raii::DescriptorSetLayout setLayout_{nullptr};
  vk::raii::PipelineLayout layout_{nullptr};
  vk::raii::ShaderModule shader_{nullptr};
  std::map<Variant, vk::raii::Pipeline> pipelines_;
};

}  // namespace lucent
