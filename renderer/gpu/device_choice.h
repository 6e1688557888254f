#pragma once
// Which Vulkan device renders (interfaces.md, "Devices"; --device): the CPU one (Mesa's
// lavapipe, on any server: the default), a GPU (a discrete one before an integrated one), or the
// best there is; and the options a Renderer opens its device with. No Vulkan header: the
// command line names them without compiling Vulkan-Hpp.
#include <optional>
#include <string>

namespace lucent {

enum class DeviceChoice { Cpu, Gpu, Auto };

struct VulkanOptions {
  // The Khronos validation layer, with every message counted (tests fail on any). The
  // command line and the service ask for it when LUCENT_VALIDATION is set (process_settings.h).
  bool validation = false;
  DeviceChoice device = DeviceChoice::Cpu;
};

// "cpu", "gpu", "auto"; nothing for another word.
inline std::optional<DeviceChoice> deviceChoiceNamed(const std::string& name) {
  if (name == "cpu") return DeviceChoice::Cpu;
  if (name == "gpu") return DeviceChoice::Gpu;
  if (name == "auto") return DeviceChoice::Auto;
  return std::nullopt;
}

}  // namespace lucent
