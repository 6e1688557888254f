#include "fuzz_targets.h"

#include <string>

#include "scene/scene_description.h"

namespace lucent::fuzz {

void sceneParser(const uint8_t* data, size_t size) {
  try {
    parseScene(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const InputError&) {
  }
}

}  // namespace lucent::fuzz
