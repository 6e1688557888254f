#pragma once
// SamplerCache: one Vulkan sampler per glTF sampler state, made on first use, and the two
// fixed samplers the passes read their inputs through.
#include <map>

#include <vulkan/vulkan_raii.hpp>

#include "model/model.h"

namespace lucent {

class SamplerCache {
 public:
  explicit SamplerCache(const vk::raii::Device& device);

  // glTF's filters and wraps; an unset filter is linear (trilinear for minification).
  const vk::raii::Sampler& sampler(const SamplerState& state);
  const vk::raii::Sampler& pointClamp() const { return pointClamp_; }    // the depth buffer
  const vk::raii::Sampler& linearClamp() const { return linearClamp_; }  // FXAA's bilinear taps

 private:
  const vk::raii::Device& device_;
  vk::raii::Sampler pointClamp_{nullptr}, linearClamp_{nullptr};
  std::map<SamplerState, vk::raii::Sampler> samplers_;
};

}  // namespace lucent
