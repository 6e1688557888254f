#pragma once
// The GLB container (glTF 2.0 section 4.4): a 12-byte header, then a JSON chunk and an
// optional binary chunk, each an 8-byte length and type before its 4-byte aligned data.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace lucent {

inline constexpr uint32_t kGlbMagic = 0x46546C67;      // "glTF"
inline constexpr uint32_t kGlbJsonChunk = 0x4E4F534A;  // "JSON"
inline constexpr uint32_t kGlbBinChunk = 0x004E4942;   // "BIN\0"

// A glTF's JSON (a GLB's first chunk, or a .gltf's whole text) and a GLB's binary chunk
// (none: nullptr), as parseGltf found them.
struct GlbChunks {
  std::string_view json;
  const uint8_t* bin = nullptr;
  size_t binSize = 0;
};

// Whether `bytes` start with the GLB magic.
bool isGlb(const std::vector<uint8_t>& bytes);

// The chunks of a GLB, its header and chunk table checked against the file's length before
// anything reads them; InputError naming `name` for a truncated or malformed container.
GlbChunks checkedGlbChunks(const std::vector<uint8_t>& bytes, const std::string& name);

// A GLB of `jsonText` (padded with spaces) and `bin` (padded with zeros).
std::vector<uint8_t> assembleGlb(const std::string& jsonText, const std::vector<uint8_t>& bin);

}  // namespace lucent
