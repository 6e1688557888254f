#pragma once
// GpuScene: a Model's vertex, instance and index buffers and its textures on the device. Made once
// per Model and kept with it, so a new camera, light rig or material only rewrites the
// small per-frame tables. Textures are uploaded the first time a drawn material uses them.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "gpu/finest_mip_level.h"
#include "gpu/vulkan_context.h"
#include "image/mip_chain.h"
#include "image/texture_decode.h"
#include "model/model.h"

namespace lucent {

// How finely a use of a texture can be sampled: the least UV change a pixel of the frame spans
// on the surfaces that use it, and its KHR_texture_transform (finest_mip_level.h). The default,
// 0, samples level 0.
struct TextureReach {
  double uvPerPixel = 0;
  glm::mat3 uvTransform{1.0f};
};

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
// The same from a chain's level `firstLevel` down: the image's level 0 is the chain's firstLevel.
Image uploadMipChain(const VulkanContext& vulkan, const MipChain& chain, bool srgb, uint32_t firstLevel = 0);

// The start of the key of an image a scene names (a thickness map, a replaced texture), not the model.
inline constexpr std::string_view kSceneImageKey = "scene:";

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
  // `imageKey` names the image's source ("gltf:3"; kSceneImageKey and the SHA-256 of a file the
  // scene names), `encoded` its bytes. An image's first use in a colour space charges its decoded
  // bytes (from its header) and leaves it pending: uploadPending decodes and uploads it, from
  // the finest level `reach` can sample (finest_mip_level.h) down. A later use that samples a
  // finer level leaves it pending again, to replace it with one that has the level.
  int texture(const std::string& imageKey, bool srgb, const SamplerState& sampler, const std::vector<uint8_t>& encoded,
              const std::string& name, const TextureLimits& limits, const TextureReach& reach);
  // Decodes the pending images in parallel (oneTBB), each with its mip chain, then uploads them:
  // with cores and memory bandwidth to spare, a frame's new textures cost about what the largest
  // does on its own (on a 2-core VM, about what they do in turn: bench/results/texture_upload.txt).
  // `cancel` is checked before each image and along a JPEG's rows. Where it throws (or a frame
  // fails before it), discardPending must follow.
  void uploadPending(const Cancellation& cancel);
  // Forgets the pending images, what they charged and the textures added since the first (the
  // next frame adds them again); a pending replacement leaves the image it would replace: none
  // is ever bound unless uploaded.
  void discardPending();
  // Whether `imageKey`'s image sampled with `sampler` has every level a frame could ask of it:
  // resident from level 0, or sampled without mipmaps. A frame need not work out its bound.
  bool holdsEveryLevel(const std::string& imageKey, bool srgb, const SamplerState& sampler) const;
  // The primitives (indices in Model::primitives) that draw material `material`.
  const std::vector<uint32_t>& primitivesOf(int material);
  // The view-independent part of primitive `index`'s mip bound, worked out on first use.
  const std::vector<UvCluster>& uvClusters(size_t index);
  size_t imageCount() const { return imageByKey_.size(); }
  // The images scenes named (keys kSceneImageKey...), which outlive the frame that named them:
  // how many, and their decoded bytes.
  std::pair<size_t, uint64_t> sceneImages() const;

  uint64_t decodedTextureBytes() const { return decodedBytes_; }
  // The bytes of the levels the images hold on the device, from each one's first level down.
  uint64_t deviceTextureBytes() const;

 private:
  const VulkanContext& vulkan_;
  uint64_t serial_;
  std::shared_ptr<const Model> model_;
  Buffer vertices_, indices_, instances_, pointAndLineVertices_, pointAndLineIndices_;
  std::vector<glm::vec3> primitiveCentres_;
  std::vector<GpuTexture> textures_;
  std::map<std::tuple<std::string, bool, SamplerState>, int> textureByKey_;  // by image key, sRGB and sampler
  // An image of the scene's: on the device from `firstLevel` down, once uploaded.
  struct ResidentImage {
    std::shared_ptr<Image> image;
    uint32_t width = 0, height = 0;  // of its level 0
    uint64_t bytes = 0;              // decoded, charged once
    uint32_t firstLevel = 0;
  };
  std::map<std::pair<std::string, bool>, ResidentImage> imageByKey_;  // by image key and sRGB
  uint64_t decodedBytes_ = 0;
  // An image to decode and upload into `image` (which textures_ holds already): new, having
  // charged its `bytes`, or replacing one whose first level was `replacedLevel`.
  struct PendingImage {
    std::pair<std::string, bool> key;  // in imageByKey_
    std::shared_ptr<Image> image;
    std::vector<uint8_t> encoded;
    std::string name;
    TextureLimits limits;
    uint64_t bytes = 0;  // decoded
    uint32_t firstLevel = 0;
    std::optional<uint32_t> replacedLevel;
  };
  // Where `key`'s image is resident, made pending first where it is new or lacks `firstLevel`.
  ResidentImage& residentImage(const std::pair<std::string, bool>& key, const std::vector<uint8_t>& encoded, const std::string& name,
                               const TextureLimits& limits, const SamplerState& sampler, const TextureReach& reach);
  void addPending(PendingImage pending);
  std::vector<std::optional<std::vector<UvCluster>>> uvClusters_;  // by primitive
  std::vector<std::vector<uint32_t>> primitivesByMaterial_;
  std::vector<PendingImage> pending_;
  size_t firstPendingTexture_ = 0;  // textures_.size() when the first pending image was added
};

}  // namespace lucent
