// A scene's material override removes a glTF texture ("baseColorTexture": null) or puts another
// image in its slot ({"uri": ...}), sampled on the slot's texture coordinates (scene.md
// "materials"). Held to the albedo layer: the base colour the G-buffer wrote.
#include <cmath>

#include <gtest/gtest.h>

#include "gpu_test.h"
#include "image/image_output.h"

namespace lucent::test {
namespace {

class TextureOverride : public GpuTest {
 protected:
  // BoxTextured seen face on, 32 x 32, with its albedo layer, under the override's fields.
  RenderedFrame frame(const std::string& materialFields, const FileResolver* files = nullptr) {
    Warnings w;
    static const auto model = loadModelFile(assetsDir() + "/BoxTextured/BoxTextured.glb", w);
    const std::string scene = R"({"model": {"uri": "m"}, "camera": {"position": [0, 0, 3], "target": [0, 0, 0], "yfov": 20},
      "materials": [{"match": "*")" +
                              materialFields + R"(}],
      "output": {"width": 32, "height": 32, "format": "exr", "antialias": "none", "aovs": ["albedo"]}})";
    return render(model, scene, nullptr, files);
  }
  std::vector<float> albedo(const std::string& materialFields, const FileResolver* files = nullptr) {
    return layer(frame(materialFields, files), Aov::Albedo);
  }
};

// The spread of the albedo's red channel over the centre's 16 x 16 pixels.
std::pair<float, float> redRange(const std::vector<float>& albedo) {
  float lo = 1e9f, hi = -1e9f;
  for (int y = 8; y < 24; ++y)
    for (int x = 8; x < 24; ++x) {
      const float r = albedo[(y * 32 + x) * 4];
      lo = std::min(lo, r);
      hi = std::max(hi, r);
    }
  return {lo, hi};
}

TEST_F(TextureOverride, ANullTextureLeavesTheFactorAlone) {
  const auto [textureLo, textureHi] = redRange(albedo(""));
  EXPECT_GT(textureHi - textureLo, 0.2f) << "the glTF's texture: the Khronos logo on the box's face";
  const auto [lo, hi] = redRange(albedo(R"(, "baseColorTexture": null, "baseColorFactor": [0.5, 0.25, 0.125, 1])"));
  EXPECT_NEAR(lo, 0.5f, 1e-3f);
  EXPECT_NEAR(hi, 0.5f, 1e-3f);
}

TEST_F(TextureOverride, AReplacedTextureIsTheScenesImageReadAsSrgb) {
  const ScratchDirectory dir("lucent-texture-override");
  writeFileAtomically((dir.path() / "grey.png").string(), encodeMap(std::vector<float>(16 * 16, 0.5f), 16, ImageFormat::Png, 8));
  const DirectoryResolver files(dir.path().string());
  // 8-bit 128 read as sRGB: ((128 / 255 + 0.055) / 1.055)^2.4.
  const float linear = 0.21586f;
  const auto [lo, hi] = redRange(albedo(R"(, "baseColorTexture": {"uri": "grey.png"})", &files));
  EXPECT_NEAR(lo, linear, 2e-3f);
  EXPECT_NEAR(hi, linear, 2e-3f);
  // A file that is not among the scene's: the error names it.
  try {
    albedo(R"(, "baseColorTexture": {"uri": "missing.png"})", &files);
    ADD_FAILURE() << "a missing texture is refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.png"), std::string::npos) << e.what();
  }
}

// Replacing the glTF's own image with itself, read from a file, changes nothing: the slot's
// sampler, texture coordinates and transform are the replaced texture's.
TEST_F(TextureOverride, TheGltfsOwnImageInItsPlaceIsTheSameImage) {
  const DirectoryResolver files(assetsDir() + "/BoxTextured/glTF");
  EXPECT_EQ(albedo(R"(, "baseColorTexture": {"uri": "CesiumLogoFlat.png"})", &files), albedo(""));
}

// A preview swapping replaced textures: every image is the one its scene names, however many
// came before (the GpuScene that keeps them starts afresh past kKeptSceneImages).
TEST_F(TextureOverride, ManyReplacementsInTurnEachDrawTheirOwn) {
  const ScratchDirectory dir("lucent-texture-swaps");
  const DirectoryResolver files(dir.path().string());
  int afresh = 0;
  for (int i = 0; i < 40; ++i) {
    const std::string name = "grey" + std::to_string(i) + ".png";
    const float grey = (64 + 4 * i) / 255.0f;
    writeFileAtomically((dir.path() / name).string(), encodeMap(std::vector<float>(16 * 16, grey), 16, ImageFormat::Png, 8));
    const float linear = std::pow((grey + 0.055f) / 1.055f, 2.4f);
    const RenderedFrame f = frame(R"(, "baseColorTexture": {"uri": ")" + name + R"("})", &files);
    const auto [lo, hi] = redRange(layer(f, Aov::Albedo));
    EXPECT_NEAR(lo, linear, 3e-3f) << name;
    EXPECT_NEAR(hi, linear, 3e-3f) << name;
    afresh += i > 0 && !f.stats.gpuSceneReused;
  }
  EXPECT_EQ(afresh, 1) << "the GpuScene started afresh once its 32 kept images were passed";
}

}  // namespace
}  // namespace lucent::test
