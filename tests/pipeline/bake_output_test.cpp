// What `lucent bake -o` and POST /v1/bake deliver, from one packager (bake_output.h).
#include <gtest/gtest.h>

#include "core/error.h"
#include "image/texture_decode.h"
#include "pipeline/bake_output.h"

namespace lucent {
namespace {

MaterialBake textureBake(std::vector<float> map, int resolution) {
  MaterialBake b;
  b.name = "skin";
  b.result.mode = bake::Mode::Texture;
  b.result.resolution = resolution;
  b.result.channels = 1;
  b.result.map = std::move(map);
  return b;
}

TEST(BakeOutput, IsNamedByAnExtensionOrAFormatInAnyCase) {
  EXPECT_EQ(bakeOutputNamed("glb"), BakeOutput::Glb);
  EXPECT_EQ(bakeOutputNamed("PNG"), BakeOutput::Png);
  EXPECT_EQ(bakeOutputNamed("Exr"), BakeOutput::Exr);
  for (const char* other : {"", "jpg", "gltf", "png "}) EXPECT_EQ(bakeOutputNamed(other), std::nullopt) << other;
  EXPECT_EQ(mediaType(BakeOutput::Glb), "model/gltf-binary");
  EXPECT_EQ(mediaType(BakeOutput::Png), "image/png");
}

TEST(BakeOutput, AMapIsTheBakesValues) {
  const MaterialBake b = textureBake({0.0f, 1.0f, 0.5f, 0.25f}, 2);
  const std::vector<uint8_t> png = thicknessMapFile(b, BakeOutput::Png, 8, "-o", "write a .glb");
  uint64_t budget = 1 << 20;
  const DecodedImage image = decodeImage(png, "map", TextureLimits{}, budget);
  ASSERT_EQ(image.width, 2);
  const uint8_t expected[] = {0, 255, 128, 64};
  for (int i = 0; i < 4; ++i) EXPECT_EQ(image.rgba[4 * i], expected[i]) << i;
}

// The service's PNG is 16-bit, the command line's as --bit-depth says; an EXR is 32-bit float.
TEST(BakeOutput, APngHasItsBitDepthAndAnExrIsAnExr) {
  const MaterialBake b = textureBake({0.0f, 1.0f, 0.5f, 0.25f}, 2);
  const std::vector<uint8_t> png16 = thicknessMapFile(b, BakeOutput::Png, 16, "?format", "ask for ?format=glb");
  ASSERT_GT(png16.size(), 25u);
  EXPECT_EQ(png16[24], 16) << "IHDR's bit depth";
  const std::vector<uint8_t> exr = thicknessMapFile(b, BakeOutput::Exr, 16, "?format", "ask for ?format=glb");
  ASSERT_GT(exr.size(), 4u);
  EXPECT_EQ(std::vector<uint8_t>(exr.begin(), exr.begin() + 4), (std::vector<uint8_t>{0x76, 0x2f, 0x31, 0x01})) << "OpenEXR's magic";
}

TEST(BakeOutput, ABakePerVertexHasNoMapAndTheErrorSaysHowToKeepIt) {
  MaterialBake b = textureBake({}, 0);
  b.result.mode = bake::Mode::Vertex;
  b.result.reason = "no TEXCOORD_0";
  try {
    thicknessMapFile(b, BakeOutput::Exr, 16, "?format", "ask for ?format=glb");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems()[0].pointer, "?format");
    EXPECT_NE(std::string(e.what()).find("material 'skin' was baked per vertex (no TEXCOORD_0): ask for ?format=glb to keep its values"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace lucent
