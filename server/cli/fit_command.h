#pragma once
// `lucent fit`: lucent's translucency fitted to a user's reference renders (translucency_fit.h,
// interfaces.md). Returns the process exit status.
#include <string>
#include <vector>

namespace lucent {

int fitCommand(const std::vector<std::string>& args);

}  // namespace lucent
