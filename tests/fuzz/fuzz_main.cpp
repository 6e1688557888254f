// libFuzzer's entry point for one target, chosen at build time (tests/fuzz/CMakeLists.txt).
#include "fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  lucent::fuzz::LUCENT_FUZZ_TARGET(data, size);
  return 0;
}
