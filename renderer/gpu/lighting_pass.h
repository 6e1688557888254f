#pragma once
// LightingPass: shades the G-buffer (lighting.comp): tiles classified and lights culled per
// subgroup, shading.md's terms (R) summed, and, unless SSAA follows, the pixel taken on to
// the display in the same pass.
#include <array>
#include <map>

#include <vulkan/vulkan_raii.hpp>

#include "gpu/frame_descriptors.h"
#include "gpu/frame_targets.h"
#include "gpu/gpu_types.h"

namespace lucent {

class LightingPass {
 public:
  // lighting.comp's specialisation constants.
  struct Variant {
    int lights;                  // LIGHT_COUNT, 0..MAX_LIGHTS
    bool translucency;           // any translucent material in the scene
    int aovs;                    // AOV_MASK: FrameShape::aovs
    int tonemap;                 // TONEMAP_*
    int output;                  // OUTPUT_*: how far towards the output pixel it goes
    bool environment;            // image-based lighting
    GbufferPrecision precision;  // the G-buffer's: which of the shader's two builds loads it
    int layer;                   // LAYER_BEAUTY or the AOV_* the image shows
    int shadowFilter;            // SHADOW_FILTER_*: NONE when no light casts
    uint32_t layers;             // the *_TARGET constants: the G-buffer's layers (FrameShape::layers)
    auto operator<=>(const Variant&) const = default;
  };

  explicit LightingPass(const vk::raii::Device& device);

  // The environment's textures and the shadow maps are bound whether or not the variant reads them.
  vk::DescriptorSet bind(FrameDescriptors& descriptors, const FrameBuffers& buffers, const FrameTargets& targets,
                         const vk::raii::Sampler& depthSampler, const EnvironmentTextures& environment,
                         const ShadowBindings& shadows) const;
  void record(const vk::raii::CommandBuffer& cmd, vk::DescriptorSet set, const Variant& variant, const gpu::OutputConstants& output,
              vk::Extent2D extent);

 private:
  const vk::raii::Pipeline& pipeline(const Variant& variant);

  const vk::raii::Device& device_;
  vk::raii::DescriptorSetLayout setLayout_{nullptr};
  vk::raii::PipelineLayout layout_{nullptr};
  std::array<vk::raii::ShaderModule, 2> shaders_{nullptr, nullptr};  // by GbufferPrecision
  std::map<Variant, vk::raii::Pipeline> pipelines_;
};

}  // namespace lucent
