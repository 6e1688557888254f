// output.layer (scene.md): the image shows one term or input of the frame. A light layer
// (translucency, direct, ambient, emission) is that AOV; a data layer (albedo, normal as
// 0.5 + 0.5 n, thickness) its value, in an 8- or 16-bit PNG as much as in EXR.
#include <cmath>

#include <gtest/gtest.h>

#include "gpu_test.h"
#include "model/procedural_mesh.h"

namespace lucent::test {
namespace {

std::string scene(const std::string& output) {
  return R"({"model": {"uri": "m"}, "camera": {"frame": {"azimuth": 30}},
    "lights": [{"type": "directional", "direction": [0.1, -0.2, 1], "intensity": 3},
               {"type": "point", "position": [1, 1, 2], "intensity": 6}],
    "materials": [{"match": "*", "baseColorFactor": [0.7, 0.5, 0.3, 1], "metallicFactor": 0, "roughnessFactor": 0.5,
                   "emissiveFactor": [0.05, 0.02, 0.01],
                   "translucency": {"power": 3, "distortion": 0.2, "tint": [1, 0.6, 0.4], "thickness": {"value": 0.7}}}],
    "output": {"width": 48, "height": 48, "antialias": "none", )" + output + "}}";
}

class Layers : public GpuTest {
 protected:
  std::shared_ptr<const Model> model = sphereModel({0, 0, 0}, 1.0, 32);
};

TEST_F(Layers, AnExrLayerIsItsAov) {
  const RenderedFrame all = render(model, scene(R"("format": "exr", "aovs": ["albedo", "normal", "thickness", "translucency", "direct",
                                                                            "ambient", "emission"])"));
  for (Aov aov : {Aov::Albedo, Aov::Normal, Aov::Thickness, Aov::Translucency, Aov::Direct, Aov::Ambient, Aov::Emission}) {
    const RenderedFrame shown = render(model, scene(R"("format": "exr", "layer": ")" + std::string(aovName(aov)) + "\""));
    const std::vector<float>& expected = layer(all, aov);
    size_t covered = 0;
    for (size_t p = 0; p < expected.size() / 4; ++p) {
      if (all.rgba[p * 4 + 3] != 1) continue;
      ++covered;
      for (int c = 0; c < 3; ++c) {
        const float e = aov == Aov::Normal ? expected[p * 4 + c] * 0.5f + 0.5f : expected[p * 4 + c];
        ASSERT_NEAR(shown.rgba[p * 4 + c], e, 1e-6f * std::max(1.0f, std::abs(e))) << aovName(aov) << " pixel " << p << " channel " << c;
      }
    }
    EXPECT_GT(covered, 500u);
  }
}

// A PNG holds a data layer's value itself: neither exposed nor tone-mapped.
TEST_F(Layers, APngDataLayerHoldsTheValue) {
  const RenderedFrame exr = render(model, scene(R"("format": "exr", "aovs": ["thickness", "albedo"])"));
  for (Aov aov : {Aov::Thickness, Aov::Albedo}) {
    const RenderedFrame png =
        render(model, scene(R"("format": "png", "bitDepth": 16, "exposure": 2, "tonemap": "aces", "layer": ")" + std::string(aovName(aov)) + "\""));
    const std::vector<float>& expected = layer(exr, aov);
    for (size_t p = 0; p < expected.size() / 4; ++p) {
      if (exr.rgba[p * 4 + 3] != 1) continue;
      for (int c = 0; c < 3; ++c) ASSERT_NEAR(png.rgba[p * 4 + c], expected[p * 4 + c], 1e-4f) << aovName(aov) << " pixel " << p;
    }
  }
}

// A light layer is shown as beauty is: through the exposure and the tone map.
TEST_F(Layers, APngLightLayerIsExposedLikeBeauty) {
  const RenderedFrame dim = render(model, scene(R"("format": "png", "bitDepth": 16, "layer": "direct", "tonemap": "none")"));
  const RenderedFrame bright = render(model, scene(R"("format": "png", "bitDepth": 16, "layer": "direct", "tonemap": "none", "exposure": 1)"));
  size_t brighter = 0;
  for (size_t i = 0; i < dim.rgba.size(); i += 4) brighter += bright.rgba[i] > dim.rgba[i] + 1e-3f;
  EXPECT_GT(brighter, 300u);
}

}  // namespace
}  // namespace lucent::test
