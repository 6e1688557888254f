#pragma once
// ForwardPass: the blended surfaces (drawnBlended in model.h: alphaMode BLEND, transmission),
// drawn after the lighting pass over its radiance, back to front, depth-tested against a copy
// of the G-buffer's opaque depth and writing that (forward.frag; shading.md B1-B3): the
// G-buffer's own stays as drawn, for a re-shade (frame_reuse.h).
#include <map>
#include <vector>

#include <glm/glm.hpp>
#include <vulkan/vulkan_raii.hpp>

#include "gpu/frame_descriptors.h"
#include "gpu/frame_targets.h"
#include "gpu/gbuffer_pass.h"
#include "gpu/gpu_scene.h"
#include "gpu/gpu_types.h"

namespace lucent {

class ForwardPass {
 public:
  // The material sets are the G-buffer pass's (`materialSetLayout`).
  ForwardPass(const vk::raii::Device& device, const vk::raii::DescriptorSetLayout& materialSetLayout);

  const vk::raii::RenderPass& renderPass() const { return renderPass_; }

  vk::DescriptorSet bind(FrameDescriptors& descriptors, const FrameBuffers& buffers, const EnvironmentTextures& environment,
                         const ShadowBindings& shadows) const;

  struct Frame {
    vk::DescriptorSet set;                               // bind()'s
    const std::vector<vk::DescriptorSet>* materialSets;  // GbufferPass::Sets::materials
    const std::vector<bool>* blended;                    // by primitive: drawn here
    int lights;
    bool environment;
    int shadowFilter;        // SHADOW_FILTER_*
    glm::vec3 eye, forward;  // the camera: the draws go back to front along `forward`
  };
  void record(const vk::raii::CommandBuffer& cmd, const FrameTargets& targets, const GpuScene& gpu,
              const std::vector<gpu::MaterialData>& materials, const Frame& frame);

 private:
  struct Variant {
    GbufferPass::Variant inputs;
    int lights;
    bool environment;
    int shadowFilter;
    auto operator<=>(const Variant&) const = default;
  };
  const vk::raii::Pipeline& pipeline(const Variant& variant);

  const vk::raii::Device& device_;
  vk::raii::DescriptorSetLayout frameSetLayout_{nullptr};
  vk::raii::PipelineLayout layout_{nullptr};
  vk::raii::RenderPass renderPass_{nullptr};
  vk::raii::ShaderModule vertexShader_{nullptr}, fragmentShader_{nullptr};
  std::map<Variant, vk::raii::Pipeline> pipelines_;
};

}  // namespace lucent
