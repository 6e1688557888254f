#pragma once
// Decoding of PNG and JPEG textures, with the image header checked before any pixel
// memory is allocated (a 1 kB PNG may claim 100k x 100k pixels).
#include <cstdint>
#include <string>
#include <vector>

#include "core/cancellation.h"

namespace lucent {

struct TextureLimits {
  int maxDimension = 16384;               // per side
  uint64_t maxDecodedBytes = 1ull << 30;  // all textures of one render, RGBA8
};

struct DecodedImage {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;  // 8 bits a channel, 4 channels
};

// Width and height from the header alone; InputError naming `name` if it is not an image.
std::pair<int, int> imageDimensions(const std::vector<uint8_t>& encoded, const std::string& name);

// What an image's header says of it: its size and the RGBA8 bytes it decodes to.
struct TextureHeader {
  int width = 0, height = 0;
  uint64_t bytes = 0;
};

// `encoded`'s header: InputError naming `name` if it is not an image, has a side over
// limits.maxDimension or more bytes than `budget` (the decoded bytes still allowed).
TextureHeader textureHeader(const std::vector<uint8_t>& encoded, const std::string& name, const TextureLimits& limits, uint64_t budget);

// Decodes to RGBA8, PNG by libspng and JPEG by libjpeg-turbo, with room reserved after the
// pixels for their mip chain (buildMipChain). `budget` is the decoded bytes still allowed; it is
// reduced by this image.
// A JPEG's decode stops with Cancelled as `cancel` fires (its rows are checked); a PNG's runs to
// its end.
DecodedImage decodeImage(const std::vector<uint8_t>& encoded, const std::string& name, const TextureLimits& limits, uint64_t& budget,
                         const Cancellation& cancel = Cancellation::none());

}  // namespace lucent
