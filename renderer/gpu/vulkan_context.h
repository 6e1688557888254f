#pragma once
// The Vulkan instance, the lavapipe device and its queue: created once per process and
// shared by every render. Headless: no surface, no window system.
#include <atomic>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include <vulkan/vulkan_raii.hpp>

#include "gpu/device_choice.h"

namespace lucent {

struct Buffer {
  vk::raii::Buffer buffer{nullptr};
  vk::raii::DeviceMemory memory{nullptr};
  void* mapped = nullptr;  // every buffer is host-visible (lavapipe's memory is the CPU's)
  vk::DeviceSize size = 0;
};

struct Image {
  vk::raii::Image image{nullptr};
  vk::raii::DeviceMemory memory{nullptr};
  vk::raii::ImageView view{nullptr};
  vk::Format format = vk::Format::eUndefined;
  vk::Extent2D extent;
  uint32_t mipLevels = 1;
};

class VulkanContext {
 public:
  explicit VulkanContext(const VulkanOptions& options);

  const vk::raii::Device& device() const { return device_; }
  const std::string& deviceName() const { return deviceName_; }
  float timestampPeriodNs() const { return timestampPeriod_; }
  // The largest point size and line width the device draws, in pixels.
  struct Widest {
    float pointSize = 1, lineWidth = 1;
  };
  Widest widest() const { return widest_; }

  Buffer createBuffer(vk::DeviceSize size, vk::BufferUsageFlags usage) const;
  // `layers` layers, and a view of `viewType` over all of them (e2DArray for an array, even of one).
  Image createImage(vk::Extent2D extent, vk::Format format, vk::ImageUsageFlags usage, uint32_t mipLevels = 1,
                    vk::ImageAspectFlags aspect = vk::ImageAspectFlagBits::eColor, uint32_t layers = 1,
                    vk::ImageViewType viewType = vk::ImageViewType::e2D) const;

  // Records with `record`, submits to the one queue and waits for completion.
  void submitAndWait(const std::function<void(const vk::raii::CommandBuffer&)>& record) const;

  // Validation messages so far (warnings and errors), and their text.
  uint32_t validationMessageCount() const { return messageCount_.load(); }
  std::vector<std::string> validationMessages() const;

 private:
  static VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT, VkDebugUtilsMessageTypeFlagsEXT,
                                                  const VkDebugUtilsMessengerCallbackDataEXT*, void*);
  uint32_t memoryType(uint32_t typeBits, vk::MemoryPropertyFlags flags) const;

  bool validation_ = false;
  vk::raii::Context context_;
  vk::raii::Instance instance_{nullptr};
  vk::raii::DebugUtilsMessengerEXT messenger_{nullptr};
  vk::raii::PhysicalDevice physicalDevice_{nullptr};
  vk::raii::Device device_{nullptr};
  vk::raii::Queue queue_{nullptr};
  vk::raii::CommandPool commandPool_{nullptr};
  vk::raii::Fence fence_{nullptr};
  uint32_t queueFamily_ = 0;
  std::string deviceName_;
  float timestampPeriod_ = 1;
  Widest widest_;
  vk::PhysicalDeviceMemoryProperties memoryProperties_;
  mutable std::mutex queueMutex_;
  std::atomic<uint32_t> messageCount_{0};
  mutable std::mutex messagesMutex_;
  std::vector<std::string> messages_;
};

}  // namespace lucent
