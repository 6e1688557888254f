#pragma once
// A glTF being rewritten into a plain GLB (internal to the renderer library): what the
// geometry decoders (meshopt_decode, draco_decode) share. The new binary chunk is buffer 0:
// a GLB's own binary chunk, then every view a decoder appends. The other buffers keep their
// files and data: URIs, renumbered; fallback buffers (EXT_meshopt_compression's, which hold
// no data) are dropped.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/cancellation.h"
#include "core/file_resolver.h"
#include "gltf/gltf_parse.h"
#include "model/model.h"

namespace lucent {

class GltfRewrite {
 public:
  // `glb`: the chunks of `bytes` when it is a GLB, else only its JSON. Throws InputError for
  // a buffer table it cannot follow. What the decoders add is held to `maxDecodedBytes` (a few
  // bytes of zeros can decode to gigabytes: the model's geometry budget, ModelLimits), and
  // `cancel` is checked before each addition.
  GltfRewrite(nlohmann::json doc, const GlbChunks& glb, const std::string& name, const FileResolver& resolver, uint64_t maxDecodedBytes,
              const Cancellation& cancel);

  nlohmann::json& doc() { return doc_; }
  const std::string& name() const { return name_; }

  // The stored bytes of buffer `index` as the input file numbers it; `at` names the referrer.
  const std::vector<uint8_t>& inputBuffer(uint64_t index, const std::string& at);
  // The bytes of bufferView `index` (its buffer in the output's numbering).
  std::vector<uint8_t> viewBytes(uint64_t index, const std::string& at);

  // `bytes` zeroed bytes at the end of the binary chunk (16-byte aligned); returns their
  // offset. TooLarge past maxDecodedBytes in all, before any of it is allocated.
  size_t appendToBinary(uint64_t bytes, const std::string& at);
  uint8_t* binaryAt(size_t offset) { return bin_.data() + offset; }
  // A new bufferView over `bytes` bytes appended to the binary chunk; returns its index.
  uint64_t appendView(uint64_t bytes, const std::string& at);

  // The GLB, with `decodedExtensions` taken out of extensionsUsed and extensionsRequired.
  std::vector<uint8_t> finish(const std::vector<std::string>& decodedExtensions);

 private:
  nlohmann::json doc_, inputBuffers_;
  const GlbChunks& glb_;
  std::string name_;
  const FileResolver& resolver_;
  std::vector<int64_t> newIndex_;     // input buffer -> output buffer; -1: dropped
  std::vector<uint64_t> inputIndex_;  // output buffer -> input buffer ([0] unused: the binary chunk)
  bool keepsBin_ = false;
  std::vector<uint8_t> bin_;
  uint64_t decoded_ = 0, maxDecodedBytes_;
  const Cancellation& cancel_;
  std::map<uint64_t, std::vector<uint8_t>> loaded_;
};

// Whether the document lists `extension` in extensionsUsed.
bool usesExtension(const nlohmann::json& doc, const std::string& extension);

// The `length` bytes at `offset` of `data`, or an InputError at `at` when they run past its end.
const uint8_t* byteRange(const std::vector<uint8_t>& data, uint64_t offset, uint64_t length, const std::string& at);

// o[key] as an unsigned integer, or a string; `fallback` when absent (else InputError at
// `at`), and InputError for a value of another JSON type.
uint64_t unsignedField(const nlohmann::json& o, const char* key, const std::string& at, std::optional<uint64_t> fallback = std::nullopt);
std::string stringField(const nlohmann::json& o, const char* key, const std::string& at,
                        std::optional<std::string> fallback = std::nullopt);

}  // namespace lucent
