// WebP written in process (image/webp_encoder.h): it decodes to the size written, its alpha is
// exact (lossless), and its colour is near what was written.
#include <cmath>

#include <gtest/gtest.h>
#include <webp/decode.h>

#include "image/webp_encoder.h"

namespace lucent {
namespace {

// A smooth picture with a hard-edged alpha: what a thumbnail over a transparent background is.
std::vector<float> thumbnailLike(int width, int height) {
  std::vector<float> v;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const bool inside = std::hypot(x - width / 2.0, y - height / 2.0) < width / 3.0;
      v.insert(v.end(), {x / float(width), y / float(height), 0.5f, inside ? 1.0f : 0.0f});
    }
  return v;
}

TEST(WebpEncoder, DecodesToTheSizeWithExactAlphaAndNearColour) {
  const int w = 96, h = 64;
  const std::vector<float> values = thumbnailLike(w, h);
  const std::vector<uint8_t> file = encodeWebp({values.data(), w, h, 4, 90});
  int dw = 0, dh = 0;
  uint8_t* decoded = WebPDecodeRGBA(file.data(), file.size(), &dw, &dh);
  ASSERT_NE(decoded, nullptr);
  ASSERT_EQ(dw, w);
  ASSERT_EQ(dh, h);
  int worstColour = 0;
  for (size_t i = 0; i < size_t(w) * h; ++i) {
    ASSERT_EQ(decoded[i * 4 + 3], values[i * 4 + 3] > 0.5f ? 255 : 0) << "alpha at " << i;
    if (decoded[i * 4 + 3] == 0) continue;  // colour under zero alpha is free
    for (int c = 0; c < 3; ++c)
      worstColour = std::max(worstColour, std::abs(decoded[i * 4 + c] - int(std::lround(values[i * 4 + c] * 255))));
  }
  WebPFree(decoded);
  EXPECT_LE(worstColour, 12);  // lossy at quality 90, 4:2:0 chroma
}

TEST(WebpEncoder, RgbWithoutAlphaDecodesOpaque) {
  const std::vector<float> rgb(8 * 8 * 3, 0.25f);
  const std::vector<uint8_t> file = encodeWebp({rgb.data(), 8, 8, 3, 50});
  WebPBitstreamFeatures features;
  ASSERT_EQ(WebPGetFeatures(file.data(), file.size(), &features), VP8_STATUS_OK);
  EXPECT_FALSE(features.has_alpha);
  EXPECT_EQ(features.width, 8);
}

}  // namespace
}  // namespace lucent
