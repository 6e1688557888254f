#pragma once
// GpuScene: a Model's vertex, instance and index buffers and its textures on the device. Made once
// per Model and kept with it, so a new camera, light rig or material only rewrites the
// small per-frame tables. Textures are uploaded the first time a drawn material uses them.
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "gpu/vulkan_context.h"
#include "image/mip_chain.h"
#include "image/texture_decode.h"
#include "model/model.h"

namespace lucent {

// A texture as a material samples it: an image, shared by every texture of the same source and
// colour space, and the sampler of this use (glTF 2.0 section 5.29: a texture is an image and a
// sampler, and many textures may name one image with different samplers).
struct GpuTexture {
  std::shared_ptr<const Image> image;
  SamplerState sampler;
};

// An image on the device, ready to sample: `levels` of `format` one after the other in `texels`.
Image uploadImage(const VulkanContext& vulkan, vk::Format format, const std::vector<MipLevel>& levels, const void* texels, size_t bytes);

// An RGBA8 image on the device (R8G8B8A8_SRGB or _UNORM), ready to sample, with its mip chain
// (built on the CPU, after the pixels in their own vector: mip_chain.h).
Image uploadTexture(const VulkanContext& vulkan, DecodedImage pixels, bool srgb);
Image uploadMipChain(const VulkanContext& vulkan, const MipChain& chain, bool srgb);

class GpuScene {
 public:
  GpuScene(const VulkanContext& vulkan, std::shared_ptr<const Model> model);

  const Model& model() const { return *model_; }
  // This GpuScene's number, one of its own among every GpuScene the process makes: what a kept
  // frame names its scene by (frame_reuse.h), as an address can be another's once it is freed.
  uint64_t serial() const { return serial_; }
  // Binds Model::vertices (binding 0), Model::instances (binding 1) and Model::indices, as
  // model_pipeline.h's pipelines read them; or Model::pointsAndLines' vertices and indices
  // with the instances (drawn at the first, the identity).
  void bindTriangles(const vk::raii::CommandBuffer& cmd) const;
  void bindPointsAndLines(const vk::raii::CommandBuffer& cmd) const;
  const std::vector<GpuTexture>& textures() const { return textures_; }
  // The centre of each primitive's bounding box, in its vertices' frame (its instances place
  // it): the forward pass's sort key (0 for a primitive whose material can never blend).
  const std::vector<glm::vec3>& primitiveCentres() const { return primitiveCentres_; }

  // The index in textures() of the texture of `imageKey`'s image sampled with `sampler`.
  // `imageKey` names the image's source ("gltf:3"; "scene:" and the SHA-256 of a file the scene
  // names), `encoded` its bytes. An image's first use in a colour space charges its decoded
  // bytes (from its header) and leaves it pending: uploadPending decodes and uploads it.
  int texture(const std::string& imageKey, bool srgb, const SamplerState& sampler, const std::vector<uint8_t>& encoded,
              const std::string& name, const TextureLimits& limits);
  // Decodes the pending images in parallel (oneTBB), each with its mip chain, then uploads them:
  // with cores and memory bandwidth to spare, a frame's new textures cost about what the largest
  // does on its own (on a 2-core VM, about what they do in turn: bench/results/texture_upload.txt).
  // `cancel` is checked before each image and along a JPEG's rows. Where it throws (or a frame
  // fails before it), discardPending must follow.
  void uploadPending(const Cancellation& cancel);
  // Forgets the pending images, what they charged and the textures added since the first (the
  // next frame adds them again): none is ever bound unless uploaded.
  void discardPending();
  size_t imageCount() const { return imageByKey_.size(); }

  uint64_t decodedTextureBytes() const { return decodedBytes_; }

 private:
  const VulkanContext& vulkan_;
  uint64_t serial_;
  std::shared_ptr<const Model> model_;
  Buffer vertices_, indices_, instances_, pointAndLineVertices_, pointAndLineIndices_;
  std::vector<glm::vec3> primitiveCentres_;
  std::vector<GpuTexture> textures_;
  std::map<std::tuple<std::string, bool, SamplerState>, int> textureByKey_;          // by image key, sRGB and sampler
  std::map<std::pair<std::string, bool>, std::shared_ptr<const Image>> imageByKey_;  // by image key and sRGB
  uint64_t decodedBytes_ = 0;
  // An image texture() charged, to be decoded into `image` (which textures_ holds already).
  struct PendingImage {
    std::pair<std::string, bool> key;  // in imageByKey_
    std::shared_ptr<Image> image;
    std::vector<uint8_t> encoded;
    std::string name;
    TextureLimits limits;
    uint64_t bytes = 0;
  };
  std::vector<PendingImage> pending_;
  size_t firstPendingTexture_ = 0;  // textures_.size() when the first pending image was added
};

}  // namespace lucent
