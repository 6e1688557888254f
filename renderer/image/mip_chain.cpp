#include "image/mip_chain.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "image/srgb.h"

namespace lucent {
namespace {

// An sRGB channel's 8-bit codes in linear light as 16-bit integers, and back: tables, so that a
// 2048² map's chain costs a few ms. 16 bits resolve a tenth of a code even where sRGB is steepest
// (its slope near black is 12.92: one 16-bit step is 0.05 of a code).
class SrgbCodes {
 public:
  SrgbCodes() : toCode_(65536) {
    for (int i = 0; i < 256; ++i) toLinear_[i] = static_cast<uint16_t>(std::lround(srgbDecode(i / 255.0f) * 65535.0f));
    for (int i = 0; i < 65536; ++i) toCode_[i] = static_cast<uint8_t>(std::lround(srgbEncode(i / 65535.0f) * 255.0f));
  }
  uint32_t linear(uint8_t code) const { return toLinear_[code]; }
  uint8_t code(uint32_t linear) const { return toCode_[linear]; }

 private:
  std::array<uint16_t, 256> toLinear_;
  std::vector<uint8_t> toCode_;
};

// One level from the level above it: 2x2 box averages (rounded half up), in linear light for
// the colour channels of an sRGB texture, of the codes themselves otherwise.
void halve(const uint8_t* above, uint32_t aw, uint32_t ah, uint8_t* out, uint32_t w, uint32_t h, const SrgbCodes* srgb) {
  for (uint32_t y = 0; y < h; ++y) {
    const uint8_t* row0 = above + 4 * size_t(std::min(2 * y, ah - 1)) * aw;
    const uint8_t* row1 = above + 4 * size_t(std::min(2 * y + 1, ah - 1)) * aw;
    uint8_t* texel = out + 4 * size_t(y) * w;
    for (uint32_t x = 0; x < w; ++x, texel += 4) {
      const size_t x0 = 4 * size_t(std::min(2 * x, aw - 1)), x1 = 4 * size_t(std::min(2 * x + 1, aw - 1));
      for (int c = 0; c < 4; ++c) {
        const uint8_t a = row0[x0 + c], b = row0[x1 + c], d = row1[x0 + c], e = row1[x1 + c];
        texel[c] = srgb && c < 3 ? srgb->code((srgb->linear(a) + srgb->linear(b) + srgb->linear(d) + srgb->linear(e) + 2) / 4)
                                 : static_cast<uint8_t>((a + b + d + e + 2) / 4);
      }
    }
  }
}

// Each level's size and offset, level 0 first.
std::vector<MipLevel> mipLevels(uint32_t w, uint32_t h) {
  std::vector<MipLevel> levels;
  size_t bytes = 0;
  for (;;) {
    levels.push_back({w, h, bytes});
    bytes += size_t(w) * h * 4;
    if (w == 1 && h == 1) return levels;
    w = std::max(w / 2, 1u);
    h = std::max(h / 2, 1u);
  }
}

}  // namespace

size_t mipChainBytes(uint32_t width, uint32_t height) {
  const MipLevel last = mipLevels(width, height).back();
  return last.offset + size_t(last.width) * last.height * 4;
}

MipChain buildMipChain(DecodedImage image, bool srgb) {
  MipChain chain;
  const auto w = static_cast<uint32_t>(image.width), h = static_cast<uint32_t>(image.height);
  chain.levels = mipLevels(w, h);
  chain.rgba = std::move(image.rgba);
  chain.rgba.resize(mipChainBytes(w, h));
  static const SrgbCodes srgbCodes;
  for (size_t i = 1; i < chain.levels.size(); ++i) {
    const MipLevel& above = chain.levels[i - 1];
    const MipLevel& level = chain.levels[i];
    halve(chain.rgba.data() + above.offset, above.width, above.height, chain.rgba.data() + level.offset, level.width, level.height,
          srgb ? &srgbCodes : nullptr);
  }
  return chain;
}

}  // namespace lucent
