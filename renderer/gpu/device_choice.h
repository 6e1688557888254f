#pragma once
// Which Vulkan device renders (interfaces.md, "Devices"; --device): the CPU one (Mesa's
// lavapipe, on any server: the default), a GPU (a discrete one before an integrated one), or the
// best there is. No Vulkan header: the command line names it without compiling Vulkan-Hpp.
#include <optional>
#include <string>

namespace lucent {

enum class DeviceChoice { Cpu, Gpu, Auto };

// "cpu", "gpu", "auto"; nothing for another word.
inline std::optional<DeviceChoice> deviceChoiceNamed(const std::string& name) {
  if (name == "cpu") return DeviceChoice::Cpu;
  if (name == "gpu") return DeviceChoice::Gpu;
  if (name == "auto") return DeviceChoice::Auto;
  return std::nullopt;
}

}  // namespace lucent
