#include "cli/command_line.h"

#include <iostream>

namespace lucent {

bool parseArguments(CLI::App& app, const std::vector<std::string>& args) {
  std::vector<std::string> lastFirst(args.rbegin(), args.rend());  // the order CLI11's parse takes
  try {
    app.parse(lastFirst);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return true;
  } catch (const CLI::ParseError& e) {
    throw InputError("", std::string(e.what()) + " (lucent " + app.get_name() + " --help lists the options)");
  }
  return false;
}

void printWarnings(const Warnings& warnings) {
  for (const std::string& line : warnings.lines) std::cerr << "lucent: warning: " << line << "\n";
}

void addDeviceOption(CLI::App& app, DeviceChoice& device) {
  app.add_option_function<std::string>(
         "--device", [&device](const std::string& name) { device = *deviceChoiceNamed(name); },
         "the Vulkan device that renders: cpu (Mesa's lavapipe), gpu (a discrete one first) or auto (a GPU if there is one) [cpu]")
      ->check(CLI::IsMember({"cpu", "gpu", "auto"}));
}

}  // namespace lucent
