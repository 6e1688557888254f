#include "gpu/model_pipeline.h"

#include <array>
#include <cstddef>
#include <vector>

#include "model/model.h"

namespace lucent {
namespace {

// Model::vertices as gbuffer.vert's inputs, location by location.
struct VertexLayout {
  vk::VertexInputBindingDescription binding{0, sizeof(Vertex), vk::VertexInputRate::eVertex};
  std::array<vk::VertexInputAttributeDescription, 7> attributes = {
      vk::VertexInputAttributeDescription(0, 0, vk::Format::eR32G32B32Sfloat, offsetof(Vertex, position)),
      vk::VertexInputAttributeDescription(1, 0, vk::Format::eR32G32B32Sfloat, offsetof(Vertex, normal)),
      vk::VertexInputAttributeDescription(2, 0, vk::Format::eR32G32B32A32Sfloat, offsetof(Vertex, tangent)),
      vk::VertexInputAttributeDescription(3, 0, vk::Format::eR32G32Sfloat, offsetof(Vertex, uv0)),
      vk::VertexInputAttributeDescription(4, 0, vk::Format::eR32G32Sfloat, offsetof(Vertex, uv1)),
      vk::VertexInputAttributeDescription(5, 0, vk::Format::eR32G32B32A32Sfloat, offsetof(Vertex, color)),
      vk::VertexInputAttributeDescription(6, 0, vk::Format::eR32G32B32Sfloat, offsetof(Vertex, thickness))};
};

}  // namespace

vk::raii::Pipeline modelPipeline(const vk::raii::Device& device, const vk::raii::PipelineLayout& layout, const vk::raii::RenderPass& pass,
                                 const ModelPipelineStages& s, const vk::PipelineDepthStencilStateCreateInfo& depth,
                                 const vk::PipelineColorBlendStateCreateInfo& blend, const DepthBias* bias) {
  std::vector stages = {vk::PipelineShaderStageCreateInfo({}, vk::ShaderStageFlagBits::eVertex, *s.vertex, "main")};
  if (s.fragment)
    stages.push_back(
        vk::PipelineShaderStageCreateInfo({}, vk::ShaderStageFlagBits::eFragment, **s.fragment, "main", s.fragmentSpecialization));
  const VertexLayout vertexLayout;
  const vk::ArrayProxyNoTemporaries<const vk::VertexInputAttributeDescription> attributes =
      s.positionsOnly ? vk::ArrayProxyNoTemporaries<const vk::VertexInputAttributeDescription>(vertexLayout.attributes[0])
                      : vk::ArrayProxyNoTemporaries<const vk::VertexInputAttributeDescription>(vertexLayout.attributes);
  vk::PipelineVertexInputStateCreateInfo vertexInput({}, vertexLayout.binding, attributes);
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
