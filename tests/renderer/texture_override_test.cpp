// A scene's material override removes a glTF texture ("baseColorTexture": null) or puts another
// image in its slot ({"uri": ...}), sampled on the slot's texture coordinates (scene.md
// "materials"). Held to the albedo layer: the base colour the G-buffer wrote.
#include <gtest/gtest.h>

#include "gpu_test.h"
#include "image/image_output.h"

namespace lucent::test {
namespace {

class TextureOverride : public GpuTest {
 protected:
  // The albedo layer of BoxTextured seen face on, 32 x 32, under the override's fields.
  std::vector<float> albedo(const std::string& materialFields, const FileResolver* files = nullptr) {
    Warnings w;
    const auto model = loadModelFile(assetsDir() + "/BoxTextured/BoxTextured.glb", w);
    const std::string scene = R"({"model": {"uri": "m"}, "camera": {"position": [0, 0, 3], "target": [0, 0, 0], "yfov": 20},
      "materials": [{"match": "*")" +
                              materialFields + R"(}],
      "output": {"width": 32, "height": 32, "format": "exr", "antialias": "none", "aovs": ["albedo"]}})";
    return layer(render(model, scene, nullptr, files), Aov::Albedo);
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

}  // namespace
}  // namespace lucent::test
