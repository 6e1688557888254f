#include "gpu/model_pipeline.h"

#include <array>
#include <cstddef>
#include <vector>

#include "model/model.h"

namespace lucent {
namespace {

// Model::vertices (binding 0) and Model::instances (binding 1, a step an instance) as
// gbuffer.vert's inputs, location by location: a mat4 takes four, a mat3 three.
struct VertexLayout {
  std::array<vk::VertexInputBindingDescription, 2> bindings = {
      vk::VertexInputBindingDescription(0, sizeof(Vertex), vk::VertexInputRate::eVertex),
      vk::VertexInputBindingDescription(1, sizeof(Instance), vk::VertexInputRate::eInstance)};
  std::array<vk::VertexInputAttributeDescription, 7> vertex = {
      vk::VertexInputAttributeDescription(0, 0, vk::Format::eR32G32B32Sfloat, offsetof(Vertex, position)),
      vk::VertexInputAttributeDescription(1, 0, vk::Format::eR32G32B32Sfloat, offsetof(Vertex, normal)),
      vk::VertexInputAttributeDescription(2, 0, vk::Format::eR32G32B32A32Sfloat, offsetof(Vertex, tangent)),
      vk::VertexInputAttributeDescription(3, 0, vk::Format::eR32G32Sfloat, offsetof(Vertex, uv0)),
      vk::VertexInputAttributeDescription(4, 0, vk::Format::eR32G32Sfloat, offsetof(Vertex, uv1)),
      vk::VertexInputAttributeDescription(5, 0, vk::Format::eR32G32B32A32Sfloat, offsetof(Vertex, color)),
      vk::VertexInputAttributeDescription(6, 0, vk::Format::eR32G32B32Sfloat, offsetof(Vertex, thickness))};
  std::array<vk::VertexInputAttributeDescription, 8> instance = {
      vk::VertexInputAttributeDescription(7, 1, vk::Format::eR32G32B32A32Sfloat, offsetof(Instance, world)),
      vk::VertexInputAttributeDescription(8, 1, vk::Format::eR32G32B32A32Sfloat, offsetof(Instance, world) + 16),
      vk::VertexInputAttributeDescription(9, 1, vk::Format::eR32G32B32A32Sfloat, offsetof(Instance, world) + 32),
      vk::VertexInputAttributeDescription(10, 1, vk::Format::eR32G32B32A32Sfloat, offsetof(Instance, world) + 48),
      vk::VertexInputAttributeDescription(11, 1, vk::Format::eR32G32B32Sfloat, offsetof(Instance, normalMatrix)),
      vk::VertexInputAttributeDescription(12, 1, vk::Format::eR32G32B32Sfloat, offsetof(Instance, normalMatrix) + 12),
      vk::VertexInputAttributeDescription(13, 1, vk::Format::eR32G32B32Sfloat, offsetof(Instance, normalMatrix) + 24),
      vk::VertexInputAttributeDescription(14, 1, vk::Format::eR32Sfloat, offsetof(Instance, handedness))};
  // What a stage reads: every attribute, or the position and the instance's world matrix.
  std::vector<vk::VertexInputAttributeDescription> read(bool positionsOnly) const {
    std::vector<vk::VertexInputAttributeDescription> attributes(vertex.begin(), positionsOnly ? vertex.begin() + 1 : vertex.end());
    attributes.insert(attributes.end(), instance.begin(), positionsOnly ? instance.begin() + 4 : instance.end());
    return attributes;
  }
};
static_assert(sizeof(Instance) == 104, "Instance is read as a mat4, a mat3 and a float, tightly packed");

}  // namespace

vk::raii::Pipeline modelPipeline(const vk::raii::Device& device, const vk::raii::PipelineLayout& layout, const vk::raii::RenderPass& pass,
                                 const ModelPipelineStages& s, const vk::PipelineDepthStencilStateCreateInfo& depth,
                                 const vk::PipelineColorBlendStateCreateInfo& blend, const DepthBias* bias) {
  std::vector stages = {vk::PipelineShaderStageCreateInfo({}, vk::ShaderStageFlagBits::eVertex, *s.vertex, "main")};
  if (s.fragment)
    stages.push_back(
        vk::PipelineShaderStageCreateInfo({}, vk::ShaderStageFlagBits::eFragment, **s.fragment, "main", s.fragmentSpecialization));
  const VertexLayout vertexLayout;
  const std::vector<vk::VertexInputAttributeDescription> attributes = vertexLayout.read(s.positionsOnly);
  vk::PipelineVertexInputStateCreateInfo vertexInput({}, vertexLayout.bindings, attributes);
  vk::PipelineInputAssemblyStateCreateInfo assembly({}, s.topology);
  vk::PipelineViewportStateCreateInfo viewport({}, 1, nullptr, 1, nullptr);
  vk::PipelineRasterizationStateCreateInfo raster({}, false, false, vk::PolygonMode::eFill, vk::CullModeFlagBits::eBack,
                                                  vk::FrontFace::eCounterClockwise, bias != nullptr, bias ? bias->constant : 0, 0,
                                                  bias ? bias->slope : 0, 1.0f);
  vk::PipelineMultisampleStateCreateInfo multisample({}, vk::SampleCountFlagBits::e1);
  std::vector dynamic = {vk::DynamicState::eViewport, vk::DynamicState::eScissor, vk::DynamicState::eCullMode};
  if (s.topology == vk::PrimitiveTopology::eLineList) dynamic.push_back(vk::DynamicState::eLineWidth);
  vk::PipelineDynamicStateCreateInfo dynamicState({}, dynamic);
  vk::GraphicsPipelineCreateInfo info({}, stages, &vertexInput, &assembly, nullptr, &viewport, &raster, &multisample, &depth, &blend,
                                      &dynamicState, *layout, *pass, 0);
  return vk::raii::Pipeline(device, nullptr, info);
}

}  // namespace lucent
