#pragma once
// The graphics pipeline of a pass that draws the model (the shadow, G-buffer and forward
// passes): Model::vertices at Model::instances through gbuffer.vert (or a stage that reads
// only their positions), triangles (or points or lines), back faces culled unless a draw sets
// its cull mode (a double-sided material), the viewport and scissor set when the pass records.
// The pass gives its fragment stage (none: depth only), its depth test and bias, and its
// blending.
#include <vulkan/vulkan_raii.hpp>

namespace lucent {

struct ModelPipelineStages {
  const vk::raii::ShaderModule& vertex;
  const vk::raii::ShaderModule* fragment;  // null: no fragment stage
  const vk::SpecializationInfo* fragmentSpecialization;
  bool positionsOnly = false;  // the vertex stage reads the position and the instance's world matrix alone
  // What the vertices assemble into: triangles, or the G-buffer pass's points and lines (a
  // line list's width is set when the pass records, as dynamic state).
  vk::PrimitiveTopology topology = vk::PrimitiveTopology::eTriangleList;
};

// Rasterisation's depth bias (Vulkan's depthBiasConstantFactor and depthBiasSlopeFactor).
struct DepthBias {
  float constant = 0, slope = 0;
};

vk::raii::Pipeline modelPipeline(const vk::raii::Device& device, const vk::raii::PipelineLayout& layout, const vk::raii::RenderPass& pass,
                                 const ModelPipelineStages& stages, const vk::PipelineDepthStencilStateCreateInfo& depth,
                                 const vk::PipelineColorBlendStateCreateInfo& blend, const DepthBias* bias = nullptr);

}  // namespace lucent
