#pragma once
// `lucent bake MODEL -o OUT.glb|OUT.png|OUT.exr`: bakes the local thickness of a model's
// materials (baking.md) through the bake cache, with a progress bar on a terminal and a
// one-line summary. Returns the exit status (interfaces.md).
#include <string>
#include <vector>

namespace lucent {

int bakeCommand(const std::vector<std::string>& args);

}  // namespace lucent
