// The texture decoders (image/texture_decode.h: libspng, libjpeg-turbo) against an independent
// one, stb_image: every PNG of the test assets the same bytes, JPEGs (the test models' and
// ones written here by libjpeg's encoder: RGB, grey and progressive, Adobe CMYK) within the
// few codes two IDCTs differ by; and damaged files refused, or drawn whole, as a browser does.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include <gtest/gtest.h>
#include <jpeglib.h>
#include <spng.h>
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

// A PNG of a gradient, written by libspng's encoder: `depth` bits a sample of `colourType`,
// interlaced or not; a palette image has a palette of 256 greys whose even entries are half
// transparent (tRNS).
std::vector<uint8_t> pngOf(uint32_t width, uint32_t height, uint8_t colourType, uint8_t depth, bool interlaced) {
  const int channels = colourType == SPNG_COLOR_TYPE_TRUECOLOR         ? 3
                       : colourType == SPNG_COLOR_TYPE_TRUECOLOR_ALPHA ? 4
                       : colourType == SPNG_COLOR_TYPE_GRAYSCALE_ALPHA ? 2
                                                                       : 1;
  const size_t rowBytes = (size_t(width) * channels * depth + 7) / 8;
  std::vector<uint8_t> pixels(rowBytes * height);
  for (size_t i = 0; i < pixels.size(); ++i) pixels[i] = static_cast<uint8_t>(i * 37 + i / rowBytes * 11);
  std::unique_ptr<spng_ctx, decltype(&spng_ctx_free)> png(spng_ctx_new(SPNG_CTX_ENCODER), &spng_ctx_free);
  spng_set_option(png.get(), SPNG_ENCODE_TO_BUFFER, 1);
  spng_ihdr ihdr{width, height, depth, colourType, 0, 0, uint8_t(interlaced ? SPNG_INTERLACE_ADAM7 : SPNG_INTERLACE_NONE)};
  spng_set_ihdr(png.get(), &ihdr);
  if (colourType == SPNG_COLOR_TYPE_INDEXED) {
    spng_plte plte{};
    plte.n_entries = 1u << depth;
    for (uint32_t i = 0; i < plte.n_entries; ++i) plte.entries[i] = {uint8_t(i), uint8_t(255 - i), uint8_t(i / 2), 255};
    spng_set_plte(png.get(), &plte);
    spng_trns trns{};
    trns.n_type3_entries = plte.n_entries;
    for (uint32_t i = 0; i < plte.n_entries; ++i) trns.type3_alpha[i] = i % 2 ? 255 : 128;
    spng_set_trns(png.get(), &trns);
  }
  EXPECT_EQ(spng_encode_image(png.get(), pixels.data(), pixels.size(), SPNG_FMT_PNG, SPNG_ENCODE_FINALIZE), 0);
  size_t size = 0;
  int error = 0;
  std::unique_ptr<uint8_t, decltype(&std::free)> bytes(static_cast<uint8_t*>(spng_get_png_buffer(png.get(), &size, &error)), &std::free);
  EXPECT_EQ(error, 0);
  return bytes ? std::vector<uint8_t>(bytes.get(), bytes.get() + size) : std::vector<uint8_t>{};
}

// Every colour type and depth glTF's PNG textures may use, interlaced too, the same bytes as stb.
TEST(TextureDecode, EveryKindOfPngDecodesToStbsBytes) {
  struct Kind {
    const char* what;
    uint8_t type, depth;
    bool interlaced;
  };
  const Kind kinds[] = {
      {"grey 1-bit", SPNG_COLOR_TYPE_GRAYSCALE, 1, false},           {"grey 8-bit", SPNG_COLOR_TYPE_GRAYSCALE, 8, false},
      {"grey 16-bit", SPNG_COLOR_TYPE_GRAYSCALE, 16, false},         {"grey and alpha", SPNG_COLOR_TYPE_GRAYSCALE_ALPHA, 8, false},
      {"RGB 16-bit", SPNG_COLOR_TYPE_TRUECOLOR, 16, false},          {"RGBA 16-bit, interlaced", SPNG_COLOR_TYPE_TRUECOLOR_ALPHA, 16, true},
      {"RGB 8-bit, interlaced", SPNG_COLOR_TYPE_TRUECOLOR, 8, true}, {"palette 4-bit with tRNS", SPNG_COLOR_TYPE_INDEXED, 4, false},
      {"palette 8-bit with tRNS", SPNG_COLOR_TYPE_INDEXED, 8, false}};
  for (const Kind& k : kinds) {
    SCOPED_TRACE(k.what);
    const std::vector<uint8_t> png = pngOf(13, 9, k.type, k.depth, k.interlaced);
    ASSERT_FALSE(png.empty());
    EXPECT_EQ(decoded(png).rgba, stbDecoded(png));
  }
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
  const std::vector<uint8_t> whole = jpegOf(64, 64, 3, JCS_RGB, false);
  std::vector<uint8_t> jpeg = whole;
  jpeg.resize(jpeg.size() / 2);
  const DecodedImage image = decoded(jpeg), wholeImage = decoded(whole);
  ASSERT_EQ(image.rgba.size(), 64u * 64 * 4);
  // The rows before the cut are the whole file's (its first 8-row band at least).
  const size_t band = 64 * 4 * 8;
  EXPECT_TRUE(std::equal(image.rgba.begin(), image.rgba.begin() + band, wholeImage.rgba.begin()));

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

// A JPEG's decode checks its request's deadline along its rows.
TEST(TextureDecode, AJpegDecodeStopsWhenCancelled) {
  Cancellation cancel;
  cancel.cancel();
  uint64_t budget = 1ull << 30;
  EXPECT_THROW(decodeImage(jpegOf(64, 64, 3, JCS_RGB, true), "late.jpg", TextureLimits{}, budget, cancel), Cancelled);
}

}  // namespace
}  // namespace lucent::test
