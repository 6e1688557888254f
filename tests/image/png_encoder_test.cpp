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

// Encodes `v`, decodes it again with stb_image and checks every sample is `v` rounded.
std::vector<uint8_t> expectRoundTrip(const std::vector<float>& v, int width, int height, int channels, int bitDepth, bool linear) {
  const std::vector<uint8_t> png = encodePng({v.data(), width, height, channels, bitDepth, linear});
  int w = 0, h = 0, c = 0;
  const bool sixteen = bitDepth == 16;
  void* pixels = sixteen ? static_cast<void*>(stbi_load_16_from_memory(png.data(), int(png.size()), &w, &h, &c, channels))
                         : static_cast<void*>(stbi_load_from_memory(png.data(), int(png.size()), &w, &h, &c, channels));
  EXPECT_NE(pixels, nullptr);
  if (!pixels) return png;
  EXPECT_EQ(w, width);
  EXPECT_EQ(h, height);
  EXPECT_EQ(c, channels);
  for (size_t i = 0; i < v.size(); ++i) {
    const float decoded = sixteen ? static_cast<const stbi_us*>(pixels)[i] : static_cast<const stbi_uc*>(pixels)[i];
    if (decoded != expected(v[i], sixteen ? 65535 : 255)) {
      ADD_FAILURE() << "sample " << i << ": " << v[i] << " decoded as " << decoded;
      break;
    }
  }
  stbi_image_free(pixels);
  return png;
}

TEST(PngEncoder, EightBitRgbaDecodesToTheRoundedValues) {
  const std::vector<uint8_t> png = expectRoundTrip(gradient(37, 23, 4), 37, 23, 4, 8, false);
  EXPECT_TRUE(hasChunk(png, "sRGB"));
  EXPECT_FALSE(hasChunk(png, "gAMA"));
  EXPECT_TRUE(hasChunk(png, "tEXt"));
}

TEST(PngEncoder, SixteenBitGreyMapDecodesToTheRoundedValuesAndIsTaggedLinear) {
  const std::vector<uint8_t> png = expectRoundTrip(gradient(64, 5, 1), 64, 5, 1, 16, true);
  EXPECT_TRUE(hasChunk(png, "gAMA"));
  EXPECT_FALSE(hasChunk(png, "sRGB"));
}

}  // namespace
}  // namespace lucent
