// output.layer (scene.md): the image shows one term or input of the frame. A light layer
// (translucency, direct, ambient, emission) is that AOV; a data layer (albedo, normal as
// 0.5 + 0.5 n, thickness) its value, in an 8- or 16-bit PNG as much as in EXR.
#include <algorithm>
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
    "output": {"width": 48, "height": 48, "antialias": "none", )" +
         output + "}}";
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

// Every covered pixel of `png` (display colour, before rounding) is `expected` (an AOV of the
// same frame, linear) put through `display`, within `tolerance`.
template <typename Display>
void expectDisplayedAs(const RenderedFrame& png, const std::vector<float>& expected, const std::vector<float>& coverage, Display display,
                       float tolerance, const std::string& what) {
  size_t covered = 0;
  for (size_t p = 0; p < expected.size() / 4; ++p) {
    if (coverage[p * 4 + 3] != 1) continue;
    ++covered;
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(png.rgba[p * 4 + c], display(expected[p * 4 + c]), tolerance) << what << " pixel " << p;
  }
  EXPECT_GT(covered, 500u) << what;
}

// A PNG holds a data layer's value itself, neither exposed nor tone-mapped, in 8 bits (the
// Display G-buffer: within a tenth of an 8-bit step, thickness being half floats there) as in
// 16 (the Float one).
TEST_F(Layers, APngDataLayerHoldsTheValue) {
  const RenderedFrame exr = render(model, scene(R"("format": "exr", "aovs": ["thickness", "albedo"])"));
  for (Aov aov : {Aov::Thickness, Aov::Albedo})
    for (int bits : {8, 16}) {
      const RenderedFrame png = render(model, scene(R"("format": "png", "bitDepth": )" + std::to_string(bits) +
                                                    R"(, "exposure": 2, "tonemap": "aces", "layer": ")" + aovName(aov) + "\""));
      expectDisplayedAs(
          png, layer(exr, aov), exr.rgba, [](float v) { return v; }, bits == 8 ? 0.1f / 255 : 1e-4f,
          std::string(aovName(aov)) + " in " + std::to_string(bits) + " bits");
    }
}

// A light layer is shown as beauty is: exposed, tone-mapped ("none": clamped), sRGB-encoded.
TEST_F(Layers, APngLightLayerIsExposedAndEncodedLikeBeauty) {
  const RenderedFrame exr = render(model, scene(R"("format": "exr", "aovs": ["direct"])"));
  const RenderedFrame png = render(model, scene(R"("format": "png", "bitDepth": 16, "layer": "direct", "tonemap": "none", "exposure": 1)"));
  auto shown = [](float v) {
    const double c = std::clamp(2.0 * v, 0.0, 1.0);
    return float(c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055);
  };
  expectDisplayedAs(png, layer(exr, Aov::Direct), exr.rgba, shown, 2e-4f, "direct");
}

// Blended surfaces are in beauty only: a layer shows what is behind them (here, nothing).
TEST_F(Layers, BlendedSurfacesAreLeftOutOfALayer) {
  auto glass = std::make_shared<Model>(*model);
  glass->materials[0].alphaMode = AlphaMode::Blend;
  glass->materials[0].baseColorFactor.a = 0.5f;
  const std::string exr = R"({"model": {"uri": "m"}, "output": {"width": 32, "height": 32, "format": "exr")";
  const RenderedFrame beauty = render(glass, exr + "}}");
  const RenderedFrame albedo = render(glass, exr + R"(, "layer": "albedo"}})");
  float beautyCoverage = 0, layerCoverage = 0;
  for (size_t p = 0; p < beauty.rgba.size() / 4; ++p) {
    beautyCoverage = std::max(beautyCoverage, beauty.rgba[p * 4 + 3]);
    layerCoverage = std::max(layerCoverage, albedo.rgba[p * 4 + 3]);
  }
  EXPECT_GT(beautyCoverage, 0.4f) << "beauty draws the blended sphere";
  EXPECT_EQ(layerCoverage, 0.0f) << "the albedo layer leaves it out";
}

}  // namespace
}  // namespace lucent::test
