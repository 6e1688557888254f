#pragma once
// `lucent serve`: the HTTP service of interfaces.md. Returns the exit status.
#include <string>
#include <vector>

namespace lucent {

int serveCommand(const std::vector<std::string>& args);

}  // namespace lucent
