#include "gpu/readback.h"

#include <vector>

#include <glm/glm.hpp>

#include "gpu/gpu_types.h"
#include "gpu/image_transition.h"

namespace lucent {
namespace {

// The 2x2 box filter of an RGBA image of twice the size.
std::vector<float> boxFiltered(const float* samples, vk::Extent2D internal, int width, int height) {
  std::vector<float> layer(size_t(width) * height * 4);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < 4; ++c) {
        float sum = 0;
        for (int s = 0; s < 4; ++s) sum += samples[((size_t(2 * y + s / 2) * internal.width) + 2 * x + s % 2) * 4 + c];
        layer[(size_t(y) * width + x) * 4 + c] = sum * 0.25f;
      }
  return layer;
}

void renormalise(std::vector<float>& normals) {
  for (size_t p = 0; p < normals.size(); p += 4) {
    const float length = glm::length(glm::vec3(normals[p], normals[p + 1], normals[p + 2]));
    if (length > 0)
      for (int c = 0; c < 3; ++c) normals[p + c] /= length;
  }
}

}  // namespace

void recordReadback(const vk::raii::CommandBuffer& cmd, const FrameTargets& t) {
  using A = vk::AccessFlagBits;
  using S = vk::PipelineStageFlagBits;
  std::vector<const Image*> sources = {&t.final};
  for (int i = 0; i < gpu::AOV_COUNT; ++i)
    if (t.shape.writes(i)) sources.push_back(&t.aovImages[i]);
  std::vector<vk::ImageMemoryBarrier> toCopy;
  for (const Image* image : sources)
    toCopy.push_back(
        imageTransition(*image, vk::ImageLayout::eGeneral, vk::ImageLayout::eTransferSrcOptimal, A::eShaderWrite, A::eTransferRead));
  cmd.pipelineBarrier(S::eComputeShader, S::eTransfer, {}, {}, {}, toCopy);
  auto copy = [&](const Image& image, const Buffer& buffer) {
    cmd.copyImageToBuffer(
        *image.image, vk::ImageLayout::eTransferSrcOptimal, *buffer.buffer,
        vk::BufferImageCopy(0, 0, 0, {vk::ImageAspectFlagBits::eColor, 0, 0, 1}, {0, 0, 0}, vk::Extent3D(image.extent, 1)));
  };
  copy(t.final, t.finalReadback);
  for (int i = 0; i < gpu::AOV_COUNT; ++i)
    if (t.shape.writes(i)) copy(t.aovImages[i], t.aovReadback[i]);
  const vk::MemoryBarrier toHost(A::eTransferWrite, A::eHostRead);
  cmd.pipelineBarrier(S::eTransfer, S::eHost, {}, toHost, {}, {});
}

RenderedImage readBack(const FrameTargets& t, const OutputDescription& o) {
  RenderedImage out;
  out.width = o.width;
  out.height = o.height;
  const float* pixels = static_cast<const float*>(t.finalReadback.mapped);
  out.rgba.assign(pixels, pixels + size_t(o.width) * o.height * 4);
  for (Aov aov : o.aovs) {
    const float* a = static_cast<const float*>(t.aovReadback[static_cast<int>(aov)].mapped);
    std::vector<float> layer;
    if (!t.shape.ssaa()) {
      layer.assign(a, a + size_t(o.width) * o.height * 4);
    } else {
      layer = boxFiltered(a, t.shape.internal, o.width, o.height);
      if (aov == Aov::Normal) renormalise(layer);
    }
    out.aovs.emplace_back(aov, std::move(layer));
  }
  return out;
}

}  // namespace lucent
