#include "image/texture_decode.h"

#include <cstring>
#include <memory>
#include <optional>

// stb_image compiled into this file alone, its functions static. Debian's libdraco.so.7 exports
// a copy of its own (55 stbi_* symbols), and a call through the dynamic linker bound to
// whichever library was loaded first: this is the copy lucent means, and nothing else can
// take its calls. PNG and JPEG only, the two formats of glTF 2.0's core.
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_ONLY_JPEG
#include <stb/stb_image.h>

#include "core/error.h"

namespace lucent {
namespace {

// A PNG's size from its IHDR chunk: stb refuses to read the header of an image it thinks
// too large to decode, and such a header must be reported as too large, not as corrupt.
std::optional<std::pair<int64_t, int64_t>> pngHeaderSize(const std::vector<uint8_t>& b) {
  static const uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (b.size() < 24 || std::memcmp(b.data(), signature, 8) != 0 || std::memcmp(b.data() + 12, "IHDR", 4) != 0) return std::nullopt;
  auto be32 = [&](size_t at) { return int64_t(b[at]) << 24 | int64_t(b[at + 1]) << 16 | int64_t(b[at + 2]) << 8 | int64_t(b[at + 3]); };
  return std::pair{be32(16), be32(20)};
}

}  // namespace

std::pair<int, int> imageDimensions(const std::vector<uint8_t>& encoded, const std::string& name) {
  int w = 0, h = 0, comp = 0;
  if (encoded.empty() || encoded.size() > static_cast<size_t>(INT32_MAX) ||
      !stbi_info_from_memory(encoded.data(), static_cast<int>(encoded.size()), &w, &h, &comp)) {
    if (const auto size = pngHeaderSize(encoded); size && size->first > 0 && size->second > 0)
      throw InputError(
          name,
          "texture header claims " + std::to_string(size->first) + "x" + std::to_string(size->second) + " pixels, more than can be decoded",
          InputErrorKind::TooLarge);
    throw InputError(name, "texture is not a PNG or JPEG image that can be decoded");
  }
  return {w, h};
}

DecodedImage decodeImage(const std::vector<uint8_t>& encoded, const std::string& name, const TextureLimits& limits, uint64_t& budget) {
  const auto [w, h] = imageDimensions(encoded, name);
  if (w <= 0 || h <= 0 || w > limits.maxDimension || h > limits.maxDimension)
    throw InputError(name,
                     "texture is " + std::to_string(w) + "x" + std::to_string(h) + "; at most " + std::to_string(limits.maxDimension) +
                         " pixels a side are allowed",
                     InputErrorKind::TooLarge);
  const uint64_t bytes = uint64_t(w) * uint64_t(h) * 4;
  if (bytes > budget)
    throw InputError(name,
                     "decoding this " + std::to_string(w) + "x" + std::to_string(h) +
                         " texture would exceed the decoded texture limit of " + std::to_string(limits.maxDecodedBytes) + " bytes",
                     InputErrorKind::TooLarge);
  int dw = 0, dh = 0, comp = 0;
  std::unique_ptr<stbi_uc, decltype(&stbi_image_free)> pixels(
      stbi_load_from_memory(encoded.data(), static_cast<int>(encoded.size()), &dw, &dh, &comp, 4), &stbi_image_free);
  if (!pixels || dw != w || dh != h)
    throw InputError(name,
                     std::string("texture could not be decoded: ") + (stbi_failure_reason() ? stbi_failure_reason() : "corrupt data"));
  budget -= bytes;
  DecodedImage image{w, h, {}};
  image.rgba.assign(pixels.get(), pixels.get() + bytes);
  return image;
}

}  // namespace lucent
