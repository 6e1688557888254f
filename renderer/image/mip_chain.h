#pragma once
// The mip chain of a texture, built on the CPU. Each level halves the one above it (floor,
// at least 1) and each of its texels is the box average of the 2x2 texels above it: the last
// row or column of an odd level has no texel below it and is left out, and a side already 1
// texel long is averaged with itself. An sRGB texture is averaged in linear
// light (16-bit, through tables), as a GPU's linear blit of an sRGB format is, and encoded
// back to the nearest sRGB code. Why not blits: lavapipe draws each vkCmdBlitImage with a shader it compiles on a
// process's first blit of each format, ~200 ms of a cold thumbnail of any textured model
// (issue 11); on the CPU the whole chain of a 2048² map costs a few ms.
#include <cstdint>
#include <vector>

#include "image/texture_decode.h"

namespace lucent {

struct MipLevel {
  uint32_t width = 0, height = 0;
  size_t offset = 0;  // of its first byte in MipChain::rgba
};

struct MipChain {
  std::vector<MipLevel> levels;  // level 0 is the image itself
  std::vector<uint8_t> rgba;     // every level, RGBA8, one after the other
};

// The bytes of every level of a width x height chain: what buildMipChain fills.
size_t mipChainBytes(uint32_t width, uint32_t height);

// floor(log2(max(width, height))) + 1 levels, down to 1x1, built after the image in its own
// pixels' vector (decodeImage leaves room for them: no copy of level 0).
MipChain buildMipChain(DecodedImage image, bool srgb);

}  // namespace lucent
