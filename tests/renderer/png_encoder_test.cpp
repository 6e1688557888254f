// PNG written in process (image/png_encoder.h): what is written is what decodes, at 8 and 16
// bits, and the file says how to read it (sRGB or linear).
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <stb/stb_image.h>

#include "image/png_encoder.h"

namespace lucent {
namespace {

bool hasChunk(const std::vector<uint8_t>& png, const std::string& type) {
  for (size_t at = 8; at + 8 <= png.size();) {
    const uint32_t length = uint32_t(png[at]) << 24 | uint32_t(png[at + 1]) << 16 | uint32_t(png[at + 2]) << 8 | png[at + 3];
    if (std::string(png.begin() + at + 4, png.begin() + at + 8) == type) return true;
    at += 12 + length;
  }
  return false;
}

// A gradient over every channel, with values outside [0, 1] and a NaN at the corners.
std::vector<float> gradient(int width, int height, int channels) {
  std::vector<float> v(size_t(width) * height * channels);
  for (size_t i = 0; i < v.size(); ++i) v[i] = float(i % 1031) / 1030.0f;
  v[0] = -0.5f;
  v[1] = 2.0f;
  v[v.size() - 1] = std::nanf("");
  return v;
}

float expected(float v, float top) { return std::round((std::isnan(v) ? 0.0f : std::fmin(std::fmax(v, 0.0f), 1.0f)) * top); }

TEST(PngEncoder, EightBitRgbaDecodesToTheRoundedValues) {
  const int w = 37, h = 23;
  const std::vector<float> v = gradient(w, h, 4);
  const std::vector<uint8_t> png = encodePng({v.data(), w, h, 4, 8, false});
  int dw = 0, dh = 0, dc = 0;
  stbi_uc* pixels = stbi_load_from_memory(png.data(), int(png.size()), &dw, &dh, &dc, 4);
  ASSERT_NE(pixels, nullptr);
  EXPECT_EQ(dw, w);
  EXPECT_EQ(dh, h);
  EXPECT_EQ(dc, 4);
  for (size_t i = 0; i < v.size(); ++i) ASSERT_EQ(pixels[i], expected(v[i], 255)) << i;
  stbi_image_free(pixels);
  EXPECT_TRUE(hasChunk(png, "sRGB"));
  EXPECT_FALSE(hasChunk(png, "gAMA"));
  EXPECT_TRUE(hasChunk(png, "tEXt"));
}

TEST(PngEncoder, SixteenBitGreyMapDecodesToTheRoundedValuesAndIsTaggedLinear) {
  const int w = 64, h = 5;
  const std::vector<float> v = gradient(w, h, 1);
  const std::vector<uint8_t> png = encodePng({v.data(), w, h, 1, 16, true});
  int dw = 0, dh = 0, dc = 0;
  stbi_us* pixels = stbi_load_16_from_memory(png.data(), int(png.size()), &dw, &dh, &dc, 1);
  ASSERT_NE(pixels, nullptr);
  EXPECT_EQ(dc, 1);
  for (size_t i = 0; i < v.size(); ++i) ASSERT_EQ(pixels[i], expected(v[i], 65535)) << i;
  stbi_image_free(pixels);
  EXPECT_TRUE(hasChunk(png, "gAMA"));
  EXPECT_FALSE(hasChunk(png, "sRGB"));
}

}  // namespace
}  // namespace lucent
