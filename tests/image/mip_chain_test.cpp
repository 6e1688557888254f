// The CPU mip chain (mip_chain.h) against values worked by hand: level sizes down to 1x1,
// box averages of the codes for linear textures, averages in linear light for sRGB ones.
#include <gtest/gtest.h>

#include "image/mip_chain.h"

namespace lucent {
namespace {

DecodedImage image(int w, int h, const std::vector<uint8_t>& greys, uint8_t alpha = 255) {
  DecodedImage img{w, h, {}};
  for (uint8_t g : greys) img.rgba.insert(img.rgba.end(), {g, g, g, alpha});
  return img;
}

TEST(MipChain, LevelsHalveDownToOneTexelAndPackOneAfterAnother) {
  const MipChain chain = buildMipChain(image(5, 2, std::vector<uint8_t>(10, 7)), false);
  ASSERT_EQ(chain.levels.size(), 3u);  // 5x2, 2x1, 1x1: floor(log2 5) + 1
  EXPECT_EQ(chain.levels[1].width, 2u);
  EXPECT_EQ(chain.levels[1].height, 1u);
  EXPECT_EQ(chain.levels[2].width, 1u);
  EXPECT_EQ(chain.levels[1].offset, 5u * 2 * 4);
  EXPECT_EQ(chain.levels[2].offset, 5u * 2 * 4 + 2 * 4);
  EXPECT_EQ(chain.rgba.size(), (10u + 2 + 1) * 4);
  for (uint8_t v : chain.rgba) EXPECT_TRUE(v == 7 || v == 255);  // a constant image stays constant
}

TEST(MipChain, LinearTexturesAverageTheirCodesRoundedHalfUp) {
  const MipChain chain = buildMipChain(image(2, 2, {0, 1, 1, 1}, 100), false);
  const uint8_t* top = chain.rgba.data() + chain.levels[1].offset;
  EXPECT_EQ(top[0], 1);  // 3/4 rounds up to 1 (truncation would give 0)
  EXPECT_EQ(top[3], 100);
  const MipChain odd = buildMipChain(image(3, 1, {0, 10, 200}), false);
  // 3x1 -> 1x1: the odd last column is left out, the single row averaged with itself: (0 + 10 + 0 + 10 + 2) / 4
  EXPECT_EQ(odd.rgba[odd.levels[1].offset], 5);
}

TEST(MipChain, EachTexelAveragesItsOwnFourTexels) {
  // A 4x4 of distinct codes: each level-1 texel is the mean of its own 2x2 block, which a
  // wrong row stride or offset would mix up.
  std::vector<uint8_t> greys(16);
  for (int i = 0; i < 16; ++i) greys[i] = static_cast<uint8_t>(16 * i);
  const MipChain chain = buildMipChain(image(4, 4, greys), false);
  const uint8_t* level1 = chain.rgba.data() + chain.levels[1].offset;
  const int expected[4] = {(0 + 16 + 64 + 80 + 2) / 4, (32 + 48 + 96 + 112 + 2) / 4, (128 + 144 + 192 + 208 + 2) / 4,
                           (160 + 176 + 224 + 240 + 2) / 4};
  for (int t = 0; t < 4; ++t) EXPECT_EQ(level1[4 * t], expected[t]) << "texel " << t;
  EXPECT_EQ(chain.rgba[chain.levels[2].offset], (expected[0] + expected[1] + expected[2] + expected[3] + 2) / 4);
}

TEST(MipChain, SrgbTexturesAverageInLinearLight) {
  // Black and white side by side average to linear 0.5: sRGB 0.7354, code 187.5 -> 188, not
  // the 128 of averaging the codes. Alpha is linear whatever the colour space.
  const MipChain chain = buildMipChain(image(2, 2, {0, 255, 0, 255}, 51), true);
  const uint8_t* top = chain.rgba.data() + chain.levels[1].offset;
  EXPECT_EQ(top[0], 188);
  EXPECT_EQ(top[1], 188);
  EXPECT_EQ(top[3], 51);
  // Every code of a constant sRGB image survives the round trip through linear light.
  for (int code = 0; code < 256; ++code) {
    const MipChain c = buildMipChain(image(2, 1, {uint8_t(code), uint8_t(code)}), true);
    ASSERT_EQ(c.rgba[c.levels[1].offset], code) << code;
  }
}

}  // namespace
}  // namespace lucent
