#include "fuzz_targets.h"

#include <vector>

#include "core/error.h"
#include "image/mip_chain.h"
#include "image/texture_decode.h"

namespace lucent::fuzz {

// At most 4096^2 and 64 MiB decoded, so that the fuzzer explores the formats, not the memory;
// the mip chain is built in place after the pixels, as the renderer builds it.
void textureDecoder(const uint8_t* data, size_t size) {
  TextureLimits limits;
  limits.maxDimension = 4096;
  limits.maxDecodedBytes = 64ull << 20;
  uint64_t budget = limits.maxDecodedBytes;
  try {
    buildMipChain(decodeImage(std::vector<uint8_t>(data, data + size), "fuzz.png", limits, budget), true);
  } catch (const InputError&) {
  }
}

}  // namespace lucent::fuzz
