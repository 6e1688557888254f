#include "gpu/gpu_scene.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <utility>

#include "core/error.h"
#include "core/invariant.h"
#include "gpu/gpu_types.h"
#include "gpu/image_transition.h"
#include "image/mip_chain.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace lucent {
namespace {

std::atomic<uint64_t> nextSerial{1};  // GpuScene::serial

Buffer uploadBuffer(const VulkanContext& vulkan, const void* data, size_t bytes, vk::BufferUsageFlags usage) {
  Buffer b = vulkan.createBuffer(bytes, usage);
  if (bytes) std::memcpy(b.mapped, data, bytes);  // a model of points alone has no triangles, and most none of them
  return b;
}

// Copies every level from `staging` and leaves the image in SHADER_READ_ONLY_OPTIMAL.
void recordUpload(const vk::raii::CommandBuffer& cmd, const Buffer& staging, const Image& img, const std::vector<MipLevel>& levels) {
  using L = vk::ImageLayout;
  using A = vk::AccessFlagBits;
  using S = vk::PipelineStageFlagBits;
  cmd.pipelineBarrier(S::eTopOfPipe, S::eTransfer, {}, {}, {},
                      imageTransition(img, L::eUndefined, L::eTransferDstOptimal, {}, A::eTransferWrite, 0, img.mipLevels));
  std::vector<vk::BufferImageCopy> copies;
  for (uint32_t level = 0; level < levels.size(); ++level) {
    const MipLevel& m = levels[level];
    copies.emplace_back(m.offset, 0, 0, vk::ImageSubresourceLayers(vk::ImageAspectFlagBits::eColor, level, 0, 1), vk::Offset3D(0, 0, 0),
                        vk::Extent3D(m.width, m.height, 1));
  }
  cmd.copyBufferToImage(*staging.buffer, *img.image, L::eTransferDstOptimal, copies);
  cmd.pipelineBarrier(
      S::eTransfer, S::eFragmentShader | S::eComputeShader, {}, {}, {},
      imageTransition(img, L::eTransferDstOptimal, L::eShaderReadOnlyOptimal, A::eTransferWrite, A::eShaderRead, 0, img.mipLevels));
}

}  // namespace

Image uploadImage(const VulkanContext& vulkan, vk::Format format, const std::vector<MipLevel>& levels, const void* texels, size_t bytes) {
  Image image =
      vulkan.createImage(vk::Extent2D(levels[0].width, levels[0].height), format,
                         vk::ImageUsageFlagBits::eSampled | vk::ImageUsageFlagBits::eTransferDst, static_cast<uint32_t>(levels.size()));
  Buffer staging = uploadBuffer(vulkan, texels, bytes, vk::BufferUsageFlagBits::eTransferSrc);
  vulkan.submitAndWait([&](const vk::raii::CommandBuffer& cmd) { recordUpload(cmd, staging, image, levels); });
  return image;
}

Image uploadMipChain(const VulkanContext& vulkan, const MipChain& chain, bool srgb, uint32_t firstLevel) {
  LUCENT_CHECK(firstLevel < chain.levels.size(), "a chain is uploaded from one of its levels");
  const size_t skipped = chain.levels[firstLevel].offset;
  std::vector<MipLevel> levels(chain.levels.begin() + firstLevel, chain.levels.end());
  for (MipLevel& level : levels) level.offset -= skipped;
  return uploadImage(vulkan, srgb ? vk::Format::eR8G8B8A8Srgb : vk::Format::eR8G8B8A8Unorm, levels, chain.rgba.data() + skipped,
                     chain.rgba.size() - skipped);
}

Image uploadTexture(const VulkanContext& vulkan, DecodedImage pixels, bool srgb) {
  return uploadMipChain(vulkan, buildMipChain(std::move(pixels), srgb), srgb);
}

namespace {

// Whether material `index`, or one a variant draws in its place, can blend.
bool mayBlend(const Model& model, int index) {
  auto blends = [&](int i) { return model.materials[i].alphaMode == AlphaMode::Blend || model.materials[i].transmission > 0; };
  if (blends(index)) return true;
  if (model.variantMaterials.empty()) return false;
  for (const auto& [variant, material] : model.variantMaterials[index])
    if (blends(material)) return true;
  return false;
}

}  // namespace

GpuScene::GpuScene(const VulkanContext& vulkan, std::shared_ptr<const Model> model)
    : vulkan_(vulkan), serial_(nextSerial++), model_(std::move(model)) {
  vertices_ =
      uploadBuffer(vulkan, model_->vertices.data(), model_->vertices.size() * sizeof(Vertex), vk::BufferUsageFlagBits::eVertexBuffer);
  indices_ = uploadBuffer(vulkan, model_->indices.data(), model_->indices.size() * sizeof(uint32_t), vk::BufferUsageFlagBits::eIndexBuffer);
  LUCENT_CHECK(!model_->instances.empty() && model_->instances[0].world == glm::mat4(1.0f),
               "points, lines and primitives placed once are drawn at the first instance, the identity");
  instances_ =
      uploadBuffer(vulkan, model_->instances.data(), model_->instances.size() * sizeof(Instance), vk::BufferUsageFlagBits::eVertexBuffer);
  const PointsAndLines& pl = model_->pointsAndLines;
  pointAndLineVertices_ =
      uploadBuffer(vulkan, pl.vertices.data(), pl.vertices.size() * sizeof(Vertex), vk::BufferUsageFlagBits::eVertexBuffer);
  pointAndLineIndices_ =
      uploadBuffer(vulkan, pl.indices.data(), pl.indices.size() * sizeof(uint32_t), vk::BufferUsageFlagBits::eIndexBuffer);
  for (const Primitive& p : model_->primitives) {
    // Only a primitive that may blend is ever sorted: a scene can change a factor's alpha, never
    // alphaMode or transmission, so an opaque model pays no pass over its indices; but a
    // variant (model.variant) can draw it with another material.
    if (!mayBlend(*model_, p.material)) {
      primitiveCentres_.emplace_back(0);
      continue;
    }
    glm::vec3 lo(3e38f), hi(-3e38f);
    for (uint32_t k = p.firstIndex; k < p.firstIndex + p.indexCount; ++k) {
      lo = glm::min(lo, model_->vertices[model_->indices[k]].position);
      hi = glm::max(hi, model_->vertices[model_->indices[k]].position);
    }
    primitiveCentres_.push_back(p.indexCount ? 0.5f * (lo + hi) : glm::vec3(0));
  }
}

void GpuScene::bindTriangles(const vk::raii::CommandBuffer& cmd) const {
  cmd.bindVertexBuffers(0, {*vertices_.buffer, *instances_.buffer}, {vk::DeviceSize(0), vk::DeviceSize(0)});
  cmd.bindIndexBuffer(*indices_.buffer, 0, vk::IndexType::eUint32);
}

void GpuScene::bindPointsAndLines(const vk::raii::CommandBuffer& cmd) const {
  cmd.bindVertexBuffers(0, {*pointAndLineVertices_.buffer, *instances_.buffer}, {vk::DeviceSize(0), vk::DeviceSize(0)});
  cmd.bindIndexBuffer(*pointAndLineIndices_.buffer, 0, vk::IndexType::eUint32);
}

std::pair<size_t, uint64_t> GpuScene::sceneImages() const {
  std::pair<size_t, uint64_t> count{0, 0};
  for (const auto& [key, image] : imageByKey_)
    if (key.first.starts_with(kSceneImageKey)) count = {count.first + 1, count.second + image.bytes};
  return count;
}

int GpuScene::texture(const std::string& imageKey, bool srgb, const SamplerState& sampler, const std::vector<uint8_t>& encoded,
                      const std::string& name, const TextureLimits& limits, const TextureReach& reach) {
  const auto key = std::tuple(imageKey, srgb, sampler);
  const auto found = textureByKey_.find(key);
  if (found == textureByKey_.end() && textures_.size() >= gpu::kMaxTextures)
    throw InputError(name, "the scene uses more than " + std::to_string(gpu::kMaxTextures) + " textures", InputErrorKind::Unrenderable);
  const ResidentImage& image = residentImage({imageKey, srgb}, encoded, name, limits, sampler, reach);
  if (found != textureByKey_.end()) return found->second;
  textures_.push_back({image.image, sampler});
  return textureByKey_[key] = static_cast<int>(textures_.size()) - 1;
}

GpuScene::ResidentImage& GpuScene::residentImage(const std::pair<std::string, bool>& key, const std::vector<uint8_t>& encoded,
                                                 const std::string& name, const TextureLimits& limits, const SamplerState& sampler,
                                                 const TextureReach& reach) {
  auto level = [&](uint32_t width, uint32_t height) {
    return sampler.mipmapped() ? finestMipLevel(reach.uvPerPixel, reach.uvTransform, width, height) : 0u;
  };
  if (auto it = imageByKey_.find(key); it != imageByKey_.end()) {
    ResidentImage& image = it->second;
    const uint32_t needed = level(image.width, image.height);
    if (needed >= image.firstLevel) return image;
    auto pending = std::find_if(pending_.begin(), pending_.end(), [&](const PendingImage& p) { return p.key == key; });
    if (pending != pending_.end())
      pending->firstLevel = needed;
    else
      addPending({key, image.image, encoded, name, limits, image.bytes, needed, image.firstLevel});
    image.firstLevel = needed;
    return image;
  }
  const TextureHeader header =
      textureHeader(encoded, name, limits, limits.maxDecodedBytes > decodedBytes_ ? limits.maxDecodedBytes - decodedBytes_ : 0);
  const ResidentImage image{std::make_shared<Image>(), uint32_t(header.width), uint32_t(header.height), header.bytes,
                            level(uint32_t(header.width), uint32_t(header.height))};
  PendingImage p{key, image.image, encoded, name, limits, header.bytes, image.firstLevel};
  addPending(std::move(p));  // first: where it throws, nothing else has changed
  decodedBytes_ += pending_.back().bytes;
  return imageByKey_[key] = image;
}

void GpuScene::addPending(PendingImage pending) {
  if (pending_.empty()) firstPendingTexture_ = textures_.size();
  pending_.push_back(std::move(pending));
}

void GpuScene::uploadPending(const Cancellation& cancel) {
  std::vector<MipChain> chains(pending_.size());
  std::vector<std::exception_ptr> failures(pending_.size());
  std::atomic<bool> failed{false};  // the images not yet begun are not decoded for nothing
  // Isolated: a thread waiting here takes no other request's tasks (a bake, a prefilter).
  tbb::this_task_arena::isolate([&] {
    tbb::parallel_for(size_t(0), pending_.size(), [&](size_t i) {
      if (failed) return;
      try {
        cancel.check();
        const PendingImage& p = pending_[i];
        uint64_t budget = p.bytes;
        chains[i] = buildMipChain(decodeImage(p.encoded, p.name, p.limits, budget, cancel), p.key.second);
      } catch (...) {
        failures[i] = std::current_exception();
        failed = true;
      }
    });
  });
  for (const std::exception_ptr& f : failures)  // the first image's, as when they were decoded in turn
    if (f) std::rethrow_exception(f);
  size_t uploaded = 0;  // left out of discardPending's undoing where a later upload throws
  try {
    for (; uploaded < pending_.size(); ++uploaded) {
      const PendingImage& p = pending_[uploaded];
      // The image replaced, if any, is destroyed as a whole once the new one is in place.
      const Image replaced = std::exchange(*p.image, uploadMipChain(vulkan_, std::exchange(chains[uploaded], {}), p.key.second,
                                                                    p.firstLevel));  // each chain freed once up
    }
  } catch (...) {
    pending_.erase(pending_.begin(), pending_.begin() + std::ptrdiff_t(uploaded));
    throw;
  }
  pending_.clear();
}

void GpuScene::discardPending() {
  if (pending_.empty()) return;
  for (const PendingImage& p : pending_) {
    if (p.replacedLevel) {
      imageByKey_[p.key].firstLevel = *p.replacedLevel;
      continue;
    }
    imageByKey_.erase(p.key);
    LUCENT_CHECK(decodedBytes_ >= p.bytes, "the decoded bytes counted include each pending image's");
    decodedBytes_ -= p.bytes;
  }
  std::erase_if(textureByKey_, [&](const auto& entry) { return size_t(entry.second) >= firstPendingTexture_; });
  textures_.resize(firstPendingTexture_);
  pending_.clear();
}

uint64_t GpuScene::deviceTextureBytes() const {
  uint64_t bytes = 0;
  for (const auto& [key, image] : imageByKey_)
    bytes += mipChainBytes(std::max(1u, image.width >> image.firstLevel), std::max(1u, image.height >> image.firstLevel));
  return bytes;
}

bool GpuScene::holdsEveryLevel(const std::string& imageKey, bool srgb, const SamplerState& sampler) const {
  const auto it = imageByKey_.find({imageKey, srgb});
  return !sampler.mipmapped() || (it != imageByKey_.end() && it->second.firstLevel == 0);
}

const std::vector<uint32_t>& GpuScene::primitivesOf(int material) {
  if (primitivesByMaterial_.empty()) {
    primitivesByMaterial_.resize(model_->materials.size());
    for (size_t i = 0; i < model_->primitives.size(); ++i) primitivesByMaterial_[model_->primitives[i].material].push_back(uint32_t(i));
  }
  return primitivesByMaterial_[material];
}

const std::vector<UvCluster>& GpuScene::uvClusters(size_t index) {
  if (uvClusters_.empty()) uvClusters_.resize(model_->primitives.size());
  std::optional<std::vector<UvCluster>>& clusters = uvClusters_[index];
  if (!clusters) clusters = uvClustersOf(*model_, model_->primitives[index]);
  return *clusters;
}

}  // namespace lucent
