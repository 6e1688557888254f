#pragma once
// `lucent render`, `lucent validate`, `lucent demo`: the command line's thin layer over the
// renderer library. Each returns the process exit status (interfaces.md).
#include <string>
#include <vector>

namespace lucent {

int renderCommand(const std::vector<std::string>& args);
int validateCommand(const std::vector<std::string>& args);
int demoCommand(const std::vector<std::string>& args);

}  // namespace lucent
