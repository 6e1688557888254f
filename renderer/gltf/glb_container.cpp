#include "gltf/glb_container.h"

#include <cstring>

#include "core/error.h"

namespace lucent {
namespace {

uint64_t aligned4(uint64_t n) { return (n + 3) & ~uint64_t(3); }

}  // namespace

bool isGlb(const std::vector<uint8_t>& bytes) {
  uint32_t magic = 0;
  if (bytes.size() >= 4) std::memcpy(&magic, bytes.data(), 4);
  return magic == kGlbMagic;
}

GlbChunks checkedGlbChunks(const std::vector<uint8_t>& bytes, const std::string& name) {
  auto u32 = [&](uint64_t at) {
    uint32_t v;
    std::memcpy(&v, bytes.data() + at, 4);
    return v;
  };
  if (bytes.size() < 20) throw InputError(name, "truncated GLB: " + std::to_string(bytes.size()) + " bytes, the header alone is 20");
  if (u32(4) != 2) throw InputError(name, "GLB version " + std::to_string(u32(4)) + " is not glTF 2.0");
  if (u32(8) > bytes.size())
    throw InputError(name, "truncated GLB: header says " + std::to_string(u32(8)) + " bytes, file has " + std::to_string(bytes.size()));
  // Every quantity below is at most 2^32 + a few bytes: 64-bit sums cannot wrap.
  const uint64_t length = u32(8);
  GlbChunks chunks;
  uint64_t at = 12;
  int chunk = 0;
  while (at + 8 <= length) {
    const uint64_t chunkLength = u32(at);
    if (at + 8 + chunkLength > length) throw InputError(name, "GLB chunk " + std::to_string(chunk) + " runs past the end of the file");
    const uint8_t* data = bytes.data() + at + 8;
    if (chunk == 0) {
      if (u32(at + 4) != kGlbJsonChunk) throw InputError(name, "GLB's first chunk is not JSON");
      chunks.json = std::string_view(reinterpret_cast<const char*>(data), chunkLength);
    } else if (chunk == 1 && u32(at + 4) == kGlbBinChunk) {
      chunks.bin = data;
      chunks.binSize = chunkLength;
    }
    at += 8 + aligned4(chunkLength);
    ++chunk;
  }
  if (chunk == 0) throw InputError(name, "GLB has no JSON chunk");
  return chunks;
}

std::vector<uint8_t> assembleGlb(const std::string& jsonText, const std::vector<uint8_t>& bin) {
  const uint64_t jsonLength = aligned4(jsonText.size()), binLength = aligned4(bin.size());
  std::vector<uint8_t> glb;
  auto u32 = [&](uint64_t v) {
    const uint32_t x = static_cast<uint32_t>(v);
    glb.insert(glb.end(), reinterpret_cast<const uint8_t*>(&x), reinterpret_cast<const uint8_t*>(&x) + 4);
  };
  u32(kGlbMagic);
  u32(2);
  u32(12 + 8 + jsonLength + 8 + binLength);
  u32(jsonLength);
  u32(kGlbJsonChunk);
  glb.insert(glb.end(), jsonText.begin(), jsonText.end());
  glb.resize(glb.size() + jsonLength - jsonText.size(), ' ');
  u32(binLength);
  u32(kGlbBinChunk);
  glb.insert(glb.end(), bin.begin(), bin.end());
  glb.resize(glb.size() + binLength - bin.size(), 0);
  return glb;
}

}  // namespace lucent
