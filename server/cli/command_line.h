#pragma once
// How every subcommand reads its arguments: with CLI11 (Debian libcli11-dev), so that a flag's
// help text, default, range and error come from its one declaration.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/error.h"
#include "gpu/device_choice.h"

namespace lucent {

// Parses a subcommand's arguments (without its name) into `app`'s options. True when --help was
// asked for: the help is printed and the command ends with 0. A bad argument is an InputError
// naming it (exit 2).
bool parseArguments(CLI::App& app, const std::vector<std::string>& args);

// "lucent: warning: ..." on stderr, a line each.
void printWarnings(const Warnings& warnings);

// --device cpu|gpu|auto: which Vulkan device renders (interfaces.md, "Devices").
void addDeviceOption(CLI::App& app, DeviceChoice& device);

}  // namespace lucent
