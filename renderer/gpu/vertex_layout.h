#pragma once
// Model::vertices as gbuffer.vert's inputs, location by location: the vertex input of every
// pass that draws the model (the G-buffer and forward passes).
#include <array>
#include <cstddef>

#include <vulkan/vulkan_raii.hpp>

#include "model/model.h"

namespace lucent {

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

}  // namespace lucent
