#include "gpu/gpu_scene.h"

#include <cmath>
#include <cstring>

#include "core/error.h"
#include "gpu/gpu_types.h"
#include "gpu/image_transition.h"

namespace lucent {
namespace {

Buffer uploadBuffer(const VulkanContext& vulkan, const void* data, size_t bytes, vk::BufferUsageFlags usage) {
  Buffer b = vulkan.createBuffer(bytes, usage);
  std::memcpy(b.mapped, data, bytes);
  return b;
}

uint32_t mipCount(uint32_t w, uint32_t h) { return static_cast<uint32_t>(std::floor(std::log2(std::max(w, h)))) + 1; }

// Copies mip 0 from `staging`, then builds the mip chain by successive linear blits; leaves
// every level in SHADER_READ_ONLY_OPTIMAL.
void recordUpload(const vk::raii::CommandBuffer& cmd, const Buffer& staging, const Image& img) {
  auto barrier = [&](uint32_t level, uint32_t count, vk::ImageLayout from, vk::ImageLayout to, vk::AccessFlags src, vk::AccessFlags dst,
                     vk::PipelineStageFlags srcStage, vk::PipelineStageFlags dstStage) {
    cmd.pipelineBarrier(srcStage, dstStage, {}, {}, {}, imageTransition(img, from, to, src, dst, level, count));
  };
  using L = vk::ImageLayout;
  using A = vk::AccessFlagBits;
  using S = vk::PipelineStageFlagBits;
  barrier(0, img.mipLevels, L::eUndefined, L::eTransferDstOptimal, {}, A::eTransferWrite, S::eTopOfPipe, S::eTransfer);
  cmd.copyBufferToImage(*staging.buffer, *img.image, L::eTransferDstOptimal,
                        vk::BufferImageCopy(0, 0, 0, {vk::ImageAspectFlagBits::eColor, 0, 0, 1}, {0, 0, 0}, vk::Extent3D(img.extent, 1)));
  int32_t w = static_cast<int32_t>(img.extent.width), h = static_cast<int32_t>(img.extent.height);
  for (uint32_t level = 1; level < img.mipLevels; ++level) {
    barrier(level - 1, 1, L::eTransferDstOptimal, L::eTransferSrcOptimal, A::eTransferWrite, A::eTransferRead, S::eTransfer, S::eTransfer);
    const int32_t nw = std::max(w / 2, 1), nh = std::max(h / 2, 1);
    vk::ImageBlit blit({vk::ImageAspectFlagBits::eColor, level - 1, 0, 1}, {vk::Offset3D(0, 0, 0), vk::Offset3D(w, h, 1)},
                       {vk::ImageAspectFlagBits::eColor, level, 0, 1}, {vk::Offset3D(0, 0, 0), vk::Offset3D(nw, nh, 1)});
    cmd.blitImage(*img.image, L::eTransferSrcOptimal, *img.image, L::eTransferDstOptimal, blit, vk::Filter::eLinear);
    barrier(level - 1, 1, L::eTransferSrcOptimal, L::eShaderReadOnlyOptimal, A::eTransferRead, A::eShaderRead, S::eTransfer,
            S::eFragmentShader);
    w = nw;
    h = nh;
  }
  barrier(img.mipLevels - 1, 1, L::eTransferDstOptimal, L::eShaderReadOnlyOptimal, A::eTransferWrite, A::eShaderRead, S::eTransfer,
          S::eFragmentShader);
}

}  // namespace

Image uploadTexture(const VulkanContext& vulkan, const DecodedImage& pixels, vk::Format format, uint32_t mipLevels) {
  Image image = vulkan.createImage(
      vk::Extent2D(pixels.width, pixels.height), format,
      vk::ImageUsageFlagBits::eSampled | vk::ImageUsageFlagBits::eTransferDst | vk::ImageUsageFlagBits::eTransferSrc, mipLevels);
  Buffer staging = uploadBuffer(vulkan, pixels.rgba.data(), pixels.rgba.size(), vk::BufferUsageFlagBits::eTransferSrc);
  vulkan.submitAndWait([&](const vk::raii::CommandBuffer& cmd) { recordUpload(cmd, staging, image); });
  return image;
}

GpuScene::GpuScene(const VulkanContext& vulkan, std::shared_ptr<const Model> model) : vulkan_(vulkan), model_(std::move(model)) {
  vertices_ =
      uploadBuffer(vulkan, model_->vertices.data(), model_->vertices.size() * sizeof(Vertex), vk::BufferUsageFlagBits::eVertexBuffer);
  indices_ = uploadBuffer(vulkan, model_->indices.data(), model_->indices.size() * sizeof(uint32_t), vk::BufferUsageFlagBits::eIndexBuffer);
}

int GpuScene::texture(const std::string& key, bool srgb, const SamplerState& sampler,
                      const std::function<const std::vector<uint8_t>&()>& encoded, const std::string& name, const TextureLimits& limits) {
  if (auto it = textureByKey_.find(key); it != textureByKey_.end()) return it->second;
  if (textures_.size() >= gpu::kMaxTextures)
    throw InputError(name, "the scene uses more than " + std::to_string(gpu::kMaxTextures) + " textures", InputErrorKind::Unrenderable);
  uint64_t budget = limits.maxDecodedBytes > decodedBytes_ ? limits.maxDecodedBytes - decodedBytes_ : 0;
  const uint64_t before = budget;
  DecodedImage decoded = decodeImage(encoded(), name, limits, budget);
  decodedBytes_ += before - budget;

  const vk::Extent2D extent(decoded.width, decoded.height);
  GpuTexture tex{
      uploadTexture(vulkan_, decoded, srgb ? vk::Format::eR8G8B8A8Srgb : vk::Format::eR8G8B8A8Unorm, mipCount(extent.width, extent.height)),
      sampler};
  textures_.push_back(std::move(tex));
  const int index = static_cast<int>(textures_.size()) - 1;
  textureByKey_[key] = index;
  return index;
}

}  // namespace lucent
