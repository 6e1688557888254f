#include "gpu/sampler_cache.h"

namespace lucent {
namespace {

vk::Filter filterOf(int gltf, vk::Filter fallback) {
  if (gltf == kGltfNearest || gltf == kGltfNearestMipmapNearest || gltf == kGltfNearestMipmapLinear) return vk::Filter::eNearest;
  if (gltf == kGltfLinear || gltf == kGltfLinearMipmapNearest || gltf == kGltfLinearMipmapLinear) return vk::Filter::eLinear;
  return fallback;
}
vk::SamplerMipmapMode mipmapOf(int minFilter) {
  return minFilter == kGltfNearestMipmapNearest || minFilter == kGltfLinearMipmapNearest ? vk::SamplerMipmapMode::eNearest
                                                                                         : vk::SamplerMipmapMode::eLinear;
}
vk::SamplerAddressMode wrapOf(int gltf) {
  if (gltf == kGltfClampToEdge) return vk::SamplerAddressMode::eClampToEdge;
  if (gltf == kGltfMirroredRepeat) return vk::SamplerAddressMode::eMirroredRepeat;
  return vk::SamplerAddressMode::eRepeat;
}

vk::raii::Sampler clampSampler(const vk::raii::Device& device, vk::Filter filter) {
  const auto clamp = vk::SamplerAddressMode::eClampToEdge;
  return vk::raii::Sampler(device, vk::SamplerCreateInfo({}, filter, filter, vk::SamplerMipmapMode::eNearest, clamp, clamp, clamp));
}

}  // namespace

SamplerCache::SamplerCache(const vk::raii::Device& device)
    : device_(device), pointClamp_(clampSampler(device, vk::Filter::eNearest)), linearClamp_(clampSampler(device, vk::Filter::eLinear)) {}

const vk::raii::Sampler& SamplerCache::sampler(const SamplerState& s) {
  if (auto it = samplers_.find(s); it != samplers_.end()) return it->second;
  // A texture without mipmaps samples level 0 only (maxLod 0.25 keeps the magnification filter).
  const bool mips = s.mipmapped();
  vk::SamplerCreateInfo info({}, filterOf(s.magFilter, vk::Filter::eLinear), filterOf(s.minFilter, vk::Filter::eLinear),
                             mipmapOf(s.minFilter), wrapOf(s.wrapS), wrapOf(s.wrapT), vk::SamplerAddressMode::eRepeat, 0.0f, false, 1.0f,
                             false, vk::CompareOp::eNever, 0.0f, mips ? VK_LOD_CLAMP_NONE : 0.25f);
  return samplers_.emplace(s, vk::raii::Sampler(device_, info)).first->second;
}

}  // namespace lucent
