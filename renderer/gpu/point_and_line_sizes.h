#pragma once
// How large the G-buffer pass draws glTF's points and lines (shading.md "Points and lines"),
// in the G-buffer's pixels: a point is a disc max(2, s / 128) output pixels across and a line
// max(1, s / 256) wide, s the output's shorter side (4 and 2 pixels at 512, 2 and 1 at 256),
// times the supersampling factor, at most what the device draws.
#include <algorithm>

#include "gpu/frame_targets.h"
#include "gpu/vulkan_context.h"

namespace lucent {

struct PointAndLineSizes {
  float pointSize, lineWidth;
};

inline PointAndLineSizes pointAndLineSizes(const FrameShape& shape, const VulkanContext::Widest& widest) {
  const float side = static_cast<float>(std::min(shape.output.width, shape.output.height));
  const float samples = static_cast<float>(shape.internal.width) / static_cast<float>(shape.output.width);
  return {std::min(std::max(2.0f, side / 128) * samples, widest.pointSize),
          std::min(std::max(1.0f, side / 256) * samples, widest.lineWidth)};
}

}  // namespace lucent
