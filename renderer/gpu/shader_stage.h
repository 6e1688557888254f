#pragma once
// What every pipeline of the passes is made from: an embedded SPIR-V module, and the values
// of its specialisation constants (constant_id 0, 1, ... in order; 4 bytes each, bools as 0/1).
#include <cstdint>
#include <initializer_list>
#include <vector>

#include <vulkan/vulkan_raii.hpp>

namespace lucent {

template <size_t N>
vk::raii::ShaderModule shaderModule(const vk::raii::Device& device, const uint32_t (&spirv)[N]) {
  return vk::raii::ShaderModule(device, vk::ShaderModuleCreateInfo({}, sizeof(spirv), spirv));
}

class Specialization {
 public:
  Specialization(std::initializer_list<int32_t> values) : values_(values) {
    for (uint32_t i = 0; i < values_.size(); ++i) entries_.emplace_back(i, i * 4, 4);
  }
  // Valid while this object lives.
  vk::SpecializationInfo info() const {
    return vk::SpecializationInfo(static_cast<uint32_t>(entries_.size()), entries_.data(), values_.size() * sizeof(int32_t),
                                  values_.data());
  }

 private:
  std::vector<int32_t> values_;
  std::vector<vk::SpecializationMapEntry> entries_;
};

}  // namespace lucent
