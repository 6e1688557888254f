#include "fuzz_targets.h"

#include <vector>

#include "core/file_resolver.h"
#include "gltf/gltf_loader.h"
#include "model/model.h"

namespace lucent::fuzz {
namespace {

// Every external buffer or image is the fuzzed input again: the mutator reaches both sides.
class EchoResolver : public FileResolver {
 public:
  explicit EchoResolver(std::vector<uint8_t> bytes) : bytes_(std::move(bytes)) {}
  std::vector<uint8_t> read(const std::string& uri) const override {
    checkRelativeUri(uri, uri);
    return bytes_;
  }

 private:
  std::vector<uint8_t> bytes_;
};

}  // namespace

void gltfLoader(const uint8_t* data, size_t size) {
  const std::vector<uint8_t> bytes(data, data + size);
  ModelLimits limits;  // the service's budgets, so that a run stays within the fuzzer's memory
  limits.maxTriangles = 5'000'000;
  limits.maxDecodedBytes = 256u << 20;
  Warnings warnings;
  try {
    loadModel(bytes, "fuzz.glb", EchoResolver(bytes), warnings, limits);
  } catch (const InputError&) {
  }
  // Posed by its first animation, at a time the input chooses: the samplers, skins and targets
  // a pose reads.
  try {
    loadModel(bytes, "fuzz.glb", EchoResolver(bytes), warnings, limits, Cancellation::none(), AnimationTime{0, (size % 16) * 0.25});
  } catch (const InputError&) {
  }
}

}  // namespace lucent::fuzz
