#include "fuzz_targets.h"

#include <vector>

#include "core/error.h"
#include "environment/environment_file.h"

namespace lucent::fuzz {

void environmentDecoder(const uint8_t* data, size_t size) {
  try {
    decodeEnvironmentFile(std::vector<uint8_t>(data, data + size), "fuzz.hdr");
  } catch (const InputError&) {
  }
}

}  // namespace lucent::fuzz
