// The texture decoders (image/texture_decode.h: libspng, libjpeg-turbo) against an independent
// one, stb_image: every PNG of the test assets the same bytes, JPEGs (the test models' and
// ones written here by libjpeg's encoder: RGB, grey and progressive, Adobe CMYK) within the
// few codes two IDCTs differ by; and damaged files refused, or drawn whole, as a browser does.
#include <csetjmp>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <gtest/gtest.h>
#include <jpeglib.h>
#include <stb/stb_image.h>

#include "core/error.h"
#include "gpu_test.h"
#include "image/texture_decode.h"

namespace lucent::test {
namespace {

namespace fs = std::filesystem;

DecodedImage decoded(const std::vector<uint8_t>& bytes, const std::string& name = "texture") {
  uint64_t budget = 1ull << 30;
  return decodeImage(bytes, name, TextureLimits{}, budget);
}

// stb_image's RGBA8 of `bytes`.
std::vector<uint8_t> stbDecoded(const std::vector<uint8_t>& bytes) {
  int w = 0, h = 0, c = 0;
  std::unique_ptr<stbi_uc, decltype(&stbi_image_free)> pixels(stbi_load_from_memory(bytes.data(), int(bytes.size()), &w, &h, &c, 4),
                                                              &stbi_image_free);
  if (!pixels) return {};
  return std::vector<uint8_t>(pixels.get(), pixels.get() + size_t(w) * h * 4);
}

int largestDifference(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  EXPECT_EQ(a.size(), b.size());
  int largest = 0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) largest = std::max(largest, std::abs(int(a[i]) - int(b[i])));
  return largest;
}

// A JPEG of a gradient, written by libjpeg's encoder: `components` of `space`, progressive or not.
std::vector<uint8_t> jpegOf(int width, int height, int components, J_COLOR_SPACE space, bool progressive) {
  jpeg_compress_struct c;
  jpeg_error_mgr errors;
  c.err = jpeg_std_error(&errors);
  jpeg_create_compress(&c);
  unsigned char* out = nullptr;
  unsigned long size = 0;
  jpeg_mem_dest(&c, &out, &size);
  c.image_width = width;
  c.image_height = height;
  c.input_components = components;
  c.in_color_space = space;
  jpeg_set_defaults(&c);
  jpeg_set_quality(&c, 90, TRUE);
  if (progressive) jpeg_simple_progression(&c);
  jpeg_start_compress(&c, TRUE);
  std::vector<unsigned char> row(size_t(width) * components);
  while (c.next_scanline < c.image_height) {
    for (int x = 0; x < width; ++x)
      for (int k = 0; k < components; ++k)
        row[size_t(x) * components + k] = static_cast<unsigned char>((x * 8 + c.next_scanline * 3 + k * 60) & 255);
    JSAMPROW rows = row.data();
    jpeg_write_scanlines(&c, &rows, 1);
  }
  jpeg_finish_compress(&c);
  std::vector<uint8_t> bytes(out, out + size);
  jpeg_destroy_compress(&c);
  std::free(out);
  return bytes;
}

TEST(TextureDecode, EveryAssetPngDecodesToStbsBytes) {
  int compared = 0;
  for (const auto& e : fs::recursive_directory_iterator(assetsDir()))
    if (e.path().extension() == ".png") {
      SCOPED_TRACE(e.path().string());
      const std::vector<uint8_t> bytes = readFile(e.path().string());
      const DecodedImage image = decoded(bytes);
      EXPECT_EQ(image.rgba, stbDecoded(bytes));
      ++compared;
    }
  EXPECT_GE(compared, 10);
}

TEST(TextureDecode, JpegsDecodeWithinThreeCodesOfStb) {
  Warnings warnings;
  const auto truck = loadModelFile(assetsDir() + "/CesiumMilkTruck/CesiumMilkTruck.glb", warnings);
  ASSERT_FALSE(truck->images.empty());
  const std::vector<std::pair<std::string, std::vector<uint8_t>>> jpegs = {{"CesiumMilkTruck's", truck->images[0].encoded},
                                                                           {"RGB", jpegOf(24, 16, 3, JCS_RGB, false)},
                                                                           {"grey, progressive", jpegOf(16, 24, 1, JCS_GRAYSCALE, true)},
                                                                           {"Adobe CMYK", jpegOf(16, 16, 4, JCS_CMYK, false)}};
  for (const auto& [what, bytes] : jpegs) {
    SCOPED_TRACE(what);
    const DecodedImage image = decoded(bytes);
    int w = 0, h = 0, c = 0;
    ASSERT_TRUE(stbi_info_from_memory(bytes.data(), int(bytes.size()), &w, &h, &c));
    EXPECT_EQ(image.width, w);
    EXPECT_EQ(image.height, h);
    EXPECT_LE(largestDifference(image.rgba, stbDecoded(bytes)), 3);
    for (size_t i = 3; i < image.rgba.size(); i += 4) ASSERT_EQ(image.rgba[i], 255) << "opaque";
  }
}

TEST(TextureDecode, AJpegCutShortIsDrawnWholeAndAPngCutShortIsRefused) {
  std::vector<uint8_t> jpeg = jpegOf(64, 64, 3, JCS_RGB, false);
  jpeg.resize(jpeg.size() / 2);
  const DecodedImage image = decoded(jpeg);
  EXPECT_EQ(image.rgba.size(), 64u * 64 * 4);

  std::vector<uint8_t> png = readFile(assetsDir() + "/BoxTextured/glTF/CesiumLogoFlat.png");
  png.resize(png.size() / 2);
  try {
    decoded(png, "logo.png");
    FAIL() << "a PNG cut short was decoded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("logo.png"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("could not be decoded"), std::string::npos) << e.what();
  }
  EXPECT_THROW(decoded({'G', 'I', 'F', '8', '9', 'a'}), InputError);
  EXPECT_THROW(decoded({0xff, 0xd8, 0xff}), InputError);
}

}  // namespace
}  // namespace lucent::test
