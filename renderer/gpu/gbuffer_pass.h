#pragma once
// GbufferPass: rasterises the model into the G-buffer (gbuffer.vert, gbuffer.frag): one draw
// a primitive, each with the pipeline variant its material and attributes need; then the
// model's points and lines (Model::pointsAndLines), which no other pass draws.
#include <array>
#include <map>
#include <tuple>
#include <vector>

#include <vulkan/vulkan_raii.hpp>

#include "gpu/frame_descriptors.h"
#include "gpu/frame_targets.h"
#include "gpu/gpu_scene.h"
#include "gpu/gpu_types.h"

namespace lucent {

class GbufferPass {
 public:
  explicit GbufferPass(const vk::raii::Device& device);

  // The render pass of the G-buffer targets of a frame of that shape (its precision and
  // layers), made on its first use.
  const vk::raii::RenderPass& renderPass(const FrameShape& shape);
  // Set 0: the frame and the material table; set 1: a material's textures (the forward and
  // shadow passes bind the same sets).
  const vk::raii::DescriptorSetLayout& frameSetLayout() const { return frameSetLayout_; }
  const vk::raii::DescriptorSetLayout& materialSetLayout() const { return materialSetLayout_; }

  struct Sets {
    vk::DescriptorSet frame;                   // set 0: the frame and the material table
    std::vector<vk::DescriptorSet> materials;  // set 1, one a material: its textures
  };
  // `textures`: SLOT_COUNT a material, in the material table's order.
  Sets bind(FrameDescriptors& descriptors, const FrameBuffers& buffers, const std::vector<vk::DescriptorImageInfo>& textures) const;

  // Draws every primitive but the blended ones (`blended`, by primitive: the forward pass's),
  // then the points and lines, lines `lineWidth` pixels wide (point_and_line_sizes.h).
  void record(const vk::raii::CommandBuffer& cmd, const FrameTargets& targets, const GpuScene& gpu,
              const std::vector<gpu::MaterialData>& materials, const Sets& sets, const std::vector<bool>& blended, float lineWidth);

  // What a draw's fragment stage reads (material_inputs.glsl's specialisation constants 0-4).
  struct Variant {
    bool textured, vertexColor, vertexThickness, meshTangents, derivativeFrame;
    auto operator<=>(const Variant&) const = default;
  };
  // `surface`: a triangle's (a point or a line is drawn without its material's normal maps).
  static Variant variantOf(const Primitive& p, const gpu::MaterialData& m, bool surface);

 private:
  const vk::raii::Pipeline& pipeline(const FrameShape& shape, const Variant& variant, vk::PrimitiveTopology topology);
  // One draw a primitive of `primitives` (indices into the buffers bound) but those `blended`
  // says the forward pass draws, as `topology` (lines `lineWidth` pixels wide).
  void recordDraws(const vk::raii::CommandBuffer& cmd, const FrameShape& shape, const std::vector<Primitive>& primitives,
                   const std::vector<gpu::MaterialData>& materials, const Sets& sets, const std::vector<bool>* blended,
                   vk::PrimitiveTopology topology, float lineWidth = 1);

  const vk::raii::Device& device_;
  vk::raii::DescriptorSetLayout frameSetLayout_{nullptr}, materialSetLayout_{nullptr};
  vk::raii::PipelineLayout layout_{nullptr};
  std::map<std::pair<GbufferPrecision, uint32_t>, vk::raii::RenderPass> renderPasses_;  // by precision and layers
  vk::raii::ShaderModule vertexShader_{nullptr}, fragmentShader_{nullptr};
  std::map<std::tuple<GbufferPrecision, uint32_t, Variant, vk::PrimitiveTopology>, vk::raii::Pipeline> pipelines_;
};

}  // namespace lucent
