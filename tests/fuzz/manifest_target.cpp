#include "fuzz_targets.h"

#include <string>

#include "pipeline/sweep_manifest.h"
#include "scene/scene_description.h"

namespace lucent::fuzz {

void manifestParser(const uint8_t* data, size_t size) {
  try {
    const ManifestLine line = readManifestLine(std::string(reinterpret_cast<const char*>(data), size), "fuzz.jsonl:1");
    parseScene(line.scene.dump());
  } catch (const InputError&) {
  }
}

}  // namespace lucent::fuzz
