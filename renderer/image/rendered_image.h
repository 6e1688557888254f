#pragma once
// RenderedImage: a frame's pixels as read back, what the encoders take.
#include <utility>
#include <vector>

#include "image/image_format.h"

namespace lucent {

// The beauty (RGBA: display-encoded for png/jpeg/webp, scene-linear for exr; straight alpha)
// at the output size, and each AOV asked for (RGBA floats, at the output size too).
struct RenderedImage {
  int width = 0, height = 0;
  std::vector<float> rgba;
  std::vector<std::pair<Aov, std::vector<float>>> aovs;
};

}  // namespace lucent
