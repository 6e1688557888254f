#include "gpu/vulkan_context.h"

#include <cstdlib>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>

#include "gpu_interface.h"

namespace lucent {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

bool layerAvailable(const vk::raii::Context& context, const char* name) {
  for (const auto& layer : context.enumerateInstanceLayerProperties())
    if (std::strcmp(layer.layerName, name) == 0) return true;
  return false;
}

// The one queue family lucent submits to: it draws the G-buffer and runs the compute passes.
std::optional<uint32_t> graphicsAndComputeFamily(const vk::raii::PhysicalDevice& device) {
  const auto families = device.getQueueFamilyProperties();
  for (uint32_t i = 0; i < families.size(); ++i)
    if (families[i].queueFlags & vk::QueueFlagBits::eGraphics && families[i].queueFlags & vk::QueueFlagBits::eCompute) return i;
  return std::nullopt;
}

// What `device` lacks of what lucent needs (interfaces.md, "Devices"), or "" when it has it all:
// Vulkan 1.3, and beyond its core RGBA16 storage images, dual-source blending (the forward
// pass's per-channel transmittance), points and lines wider than a pixel, subgroup reductions in
// compute (with which the lighting pass classifies its tiles), the attachments, samplers and
// storage images the passes bind, and one queue for graphics and compute.
std::string missingAbilities(const vk::raii::PhysicalDevice& device) {
  if (device.getProperties().apiVersion < VK_API_VERSION_1_3) return "Vulkan 1.3";
  if (!device.getFeatures().shaderStorageImageExtendedFormats) return "RGBA16 storage images (shaderStorageImageExtendedFormats)";
  if (!device.getFeatures().dualSrcBlend) return "dual-source blending (dualSrcBlend)";
  if (!device.getFeatures().largePoints || !device.getFeatures().wideLines)
    return "points and lines wider than a pixel (largePoints, wideLines)";
  // The G-buffer's targets and layers at once; a material's textures in the forward pass with
  // the environment's two and the shadow maps; the lighting pass's G-buffer, output and AOVs.
  const vk::PhysicalDeviceLimits limits = device.getProperties().limits;
  const uint32_t targets = 4 + gpu::GBUFFER_LAYER_TARGETS, samplers = gpu::SLOT_COUNT + 3, images = targets + 1 + gpu::AOV_COUNT;
  if (limits.maxColorAttachments < targets) return std::to_string(targets) + " colour attachments (maxColorAttachments)";
  if (limits.maxPerStageDescriptorSamplers < samplers)
    return std::to_string(samplers) + " samplers a stage (maxPerStageDescriptorSamplers)";
  if (limits.maxPerStageDescriptorStorageImages < images)
    return std::to_string(images) + " storage images a stage (maxPerStageDescriptorStorageImages)";
  const auto chain = device.getProperties2<vk::PhysicalDeviceProperties2, vk::PhysicalDeviceSubgroupProperties>();
  const auto& subgroup = chain.get<vk::PhysicalDeviceSubgroupProperties>();
  const auto needed = vk::SubgroupFeatureFlagBits::eBasic | vk::SubgroupFeatureFlagBits::eVote | vk::SubgroupFeatureFlagBits::eArithmetic;
  if ((subgroup.supportedOperations & needed) != needed || !(subgroup.supportedStages & vk::ShaderStageFlagBits::eCompute))
    return "compute subgroup arithmetic and vote operations";
  if (!graphicsAndComputeFamily(device)) return "a queue family for both graphics and compute";
  return "";
}

// How much `choice` wants a device of `type`: 0 not at all; the highest is taken.
int preference(DeviceChoice choice, vk::PhysicalDeviceType type) {
  using T = vk::PhysicalDeviceType;
  const int gpu = type == T::eDiscreteGpu ? 2 : type == T::eIntegratedGpu ? 1 : 0;
  switch (choice) {
    case DeviceChoice::Cpu: return type == T::eCpu ? 1 : 0;
    case DeviceChoice::Gpu: return gpu;
    case DeviceChoice::Auto: return gpu ? gpu + 1 : type == T::eCpu ? 1 : 0;
  }
  return 0;
}

const char* choiceName(DeviceChoice choice) { return choice == DeviceChoice::Cpu ? "CPU" : choice == DeviceChoice::Gpu ? "GPU" : ""; }

}  // namespace

VKAPI_ATTR VkBool32 VKAPI_CALL VulkanContext::onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT,
                                                        const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  auto* self = static_cast<VulkanContext*>(user);
  if (severity < VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) return VK_FALSE;
  self->messageCount_++;
  std::lock_guard lock(self->messagesMutex_);
  if (self->messages_.size() < 64) self->messages_.emplace_back(data->pMessage ? data->pMessage : "");
  return VK_FALSE;
}

std::vector<std::string> VulkanContext::validationMessages() const {
  std::lock_guard lock(messagesMutex_);
  return messages_;
}

VulkanContext::VulkanContext(const VulkanOptions& options) : validation_(options.validation) {
  if (validation_ && !layerAvailable(context_, kValidationLayer))
    throw std::runtime_error("the Vulkan validation layer was asked for but is not installed (Debian: vulkan-validationlayers)");

  vk::ApplicationInfo app("lucent", 1, "lucent", 1, VK_API_VERSION_1_3);
  std::vector<const char*> layers, extensions;
  if (validation_) {
    layers.push_back(kValidationLayer);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  }
  vk::DebugUtilsMessengerCreateInfoEXT messengerInfo(
      {}, vk::DebugUtilsMessageSeverityFlagBitsEXT::eWarning | vk::DebugUtilsMessageSeverityFlagBitsEXT::eError,
      vk::DebugUtilsMessageTypeFlagBitsEXT::eGeneral | vk::DebugUtilsMessageTypeFlagBitsEXT::eValidation |
          vk::DebugUtilsMessageTypeFlagBitsEXT::ePerformance,
      &VulkanContext::onMessage, this);
  vk::InstanceCreateInfo instanceInfo({}, &app, layers, extensions);
  if (validation_) instanceInfo.pNext = &messengerInfo;  // also catches messages of instance creation
  instance_ = vk::raii::Instance(context_, instanceInfo);
  if (validation_) messenger_ = vk::raii::DebugUtilsMessengerEXT(instance_, messengerInfo);

  // lavapipe is the CPU device; lucent renders there on any server, and elsewhere if asked.
  int best = 0;
  std::string passedOver;  // devices of the kind asked for that lack something, and what
  for (auto& candidate : vk::raii::PhysicalDevices(instance_)) {
    const auto props = candidate.getProperties();
    const int wanted = preference(options.device, props.deviceType);
    if (wanted <= best) continue;
    if (const std::string missing = missingAbilities(candidate); !missing.empty()) {
      passedOver += std::string("; ") + props.deviceName.data() + " lacks " + missing;
      continue;
    }
    best = wanted;
    deviceName_ = props.deviceName.data();
    timestampPeriod_ = props.limits.timestampPeriod;
    widest_ = {props.limits.pointSizeRange[1], props.limits.lineWidthRange[1]};
    physicalDevice_ = std::move(candidate);
  }
  if (!*physicalDevice_)
    throw std::runtime_error(std::string("no Vulkan ") + choiceName(options.device) + (options.device == DeviceChoice::Auto ? "" : " ") +
                             "device that lucent can render on" + passedOver +
                             (options.device == DeviceChoice::Gpu ? " (--device cpu renders on Mesa's lavapipe)"
                                                                  : ": install Mesa's lavapipe (Debian: mesa-vulkan-drivers)"));
  queueFamily_ = *graphicsAndComputeFamily(physicalDevice_);
  const float priority = 1.0f;
  vk::DeviceQueueCreateInfo queueInfo({}, queueFamily_, 1, &priority);
  vk::PhysicalDeviceFeatures features;
  features.shaderStorageImageExtendedFormats = true;  // the lighting pass loads the RGBA16 G-buffer target
  features.dualSrcBlend = true;                       // the forward pass blends by its transmittance
  features.largePoints = true;                        // the G-buffer pass's points are discs a few pixels across
  features.wideLines = true;                          // and its lines one to a few pixels wide
  vk::DeviceCreateInfo deviceInfo({}, queueInfo, {}, {}, &features);
  device_ = vk::raii::Device(physicalDevice_, deviceInfo);
  queue_ = device_.getQueue(queueFamily_, 0);
  commandPool_ = vk::raii::CommandPool(device_, {vk::CommandPoolCreateFlagBits::eResetCommandBuffer, queueFamily_});
  fence_ = vk::raii::Fence(device_, vk::FenceCreateInfo());
  memoryProperties_ = physicalDevice_.getMemoryProperties();
}

uint32_t VulkanContext::memoryType(uint32_t typeBits, vk::MemoryPropertyFlags flags) const {
  for (uint32_t i = 0; i < memoryProperties_.memoryTypeCount; ++i)
    if ((typeBits & (1u << i)) && (memoryProperties_.memoryTypes[i].propertyFlags & flags) == flags) return i;
  throw std::runtime_error("no Vulkan memory type with the required properties");
}

Buffer VulkanContext::createBuffer(vk::DeviceSize size, vk::BufferUsageFlags usage) const {
  Buffer b;
  b.size = std::max<vk::DeviceSize>(size, 16);
  b.buffer = vk::raii::Buffer(device_, vk::BufferCreateInfo({}, b.size, usage));
  const auto req = b.buffer.getMemoryRequirements();
  b.memory = vk::raii::DeviceMemory(
      device_, vk::MemoryAllocateInfo(req.size, memoryType(req.memoryTypeBits, vk::MemoryPropertyFlagBits::eHostVisible |
                                                                                   vk::MemoryPropertyFlagBits::eHostCoherent)));
  b.buffer.bindMemory(*b.memory, 0);
  b.mapped = b.memory.mapMemory(0, VK_WHOLE_SIZE);
  return b;
}

Image VulkanContext::createImage(vk::Extent2D extent, vk::Format format, vk::ImageUsageFlags usage, uint32_t mipLevels,
                                 vk::ImageAspectFlags aspect, uint32_t layers, vk::ImageViewType viewType) const {
  Image img;
  img.format = format;
  img.extent = extent;
  img.mipLevels = mipLevels;
  img.image = vk::raii::Image(device_, vk::ImageCreateInfo({}, vk::ImageType::e2D, format, vk::Extent3D(extent, 1), mipLevels, layers,
                                                           vk::SampleCountFlagBits::e1, vk::ImageTiling::eOptimal, usage));
  const auto req = img.image.getMemoryRequirements();
  img.memory = vk::raii::DeviceMemory(
      device_, vk::MemoryAllocateInfo(req.size, memoryType(req.memoryTypeBits, vk::MemoryPropertyFlagBits::eDeviceLocal)));
  img.image.bindMemory(*img.memory, 0);
  img.view = vk::raii::ImageView(
      device_, vk::ImageViewCreateInfo({}, *img.image, viewType, format, {}, vk::ImageSubresourceRange(aspect, 0, mipLevels, 0, layers)));
  return img;
}

void VulkanContext::submitAndWait(const std::function<void(const vk::raii::CommandBuffer&)>& record) const {
  std::lock_guard lock(queueMutex_);
  vk::raii::CommandBuffers buffers(device_, vk::CommandBufferAllocateInfo(*commandPool_, vk::CommandBufferLevel::ePrimary, 1));
  const vk::raii::CommandBuffer& cmd = buffers[0];
  cmd.begin(vk::CommandBufferBeginInfo(vk::CommandBufferUsageFlagBits::eOneTimeSubmit));
  record(cmd);
  cmd.end();
  device_.resetFences(*fence_);
  vk::CommandBuffer raw = *cmd;
  queue_.submit(vk::SubmitInfo({}, {}, raw), *fence_);
  if (device_.waitForFences(*fence_, VK_TRUE, UINT64_MAX) != vk::Result::eSuccess) throw std::runtime_error("Vulkan queue wait failed");
}

}  // namespace lucent
