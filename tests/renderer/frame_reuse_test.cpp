// The re-shade (renderer/gpu/frame_reuse.h): a frame that takes the G-buffer or the shadow
// maps a frame before it drew must be the same image, byte for byte, as the same scene drawn
// from scratch; and it takes them only where the scene changed nothing those passes read.
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "gpu_test.h"

namespace lucent::test {
namespace {

using nlohmann::json;

// The bunny, translucent, lit by a key light and by a back light travelling towards the camera
// (both casting), and the built-in studio.
json baseScene() {
  return json::parse(R"({"model": {"uri": "m"}, "camera": {"frame": {"azimuth": 30, "elevation": 20}},
    "lights": [{"type": "directional", "direction": [-0.4, -1, -0.3], "intensity": 2},
               {"type": "directional", "direction": [0.47, 0.1, 0.81], "intensity": 3, "translucencyScale": 2}],
    "materials": [{"match": "*", "baseColorFactor": [0.8, 0.7, 0.6, 1], "roughnessFactor": 0.5,
                   "translucency": {"power": 4, "distortion": 0.2, "scale": 1, "tint": [1, 0.4, 0.3], "thickness": {"value": 0.4}}}],
    "output": {"width": 96, "height": 96}})");
}

std::shared_ptr<const Model> bunny() {
  Warnings warnings;
  return loadModelFile(assetsDir() + "/StanfordBunny-5k/bunny.glb", warnings);
}

struct Change {
  const char* what;
  void (*apply)(json&);
  bool gbufferReused, shadowsReused;
};

const Change kChanges[] = {
    {"translucency power, distortion, ambient and scale",
     [](json& s) {
       s["materials"][0]["translucency"].update({{"power", 9}, {"distortion", 0.6}, {"ambient", 0.1}, {"scale", 2.5}});
     },
     true, true},
    {"translucency wrap and diffuse scale",
     [](json& s) {
       s["materials"][0]["translucency"].update({{"wrap", {0.3, 0.2, 0.1}}, {"diffuseScale", 1.4}});
     },
     true, true},
    {"light intensity, colour and translucency scale",
     [](json& s) {
       s["lights"][0].update({{"intensity", 5}, {"color", {1, 0.8, 0.6}}});
       s["lights"][1]["translucencyScale"] = 0.5;
     },
     true, true},
    {"exposure, tone map and background",
     [](json& s) {
       s["output"].update({{"exposure", 1.5}, {"tonemap", "aces"}, {"background", {0.1, 0.2, 0.3, 1}}});
     },
     true, true},
    {"environment intensity and rotation, ambient",
     [](json& s) {
       s["environment"] = {{"intensity", 2}, {"rotation", 90}};
       s["ambient"] = {{"intensity", 0.2}};
     },
     true, true},
    {"a light's direction",
     [](json& s) {
       s["lights"][0]["direction"] = {0.5, -1, -0.2};
     },
     true, false},
    {"base colour, metallic and roughness",
     [](json& s) {
       s["materials"][0].update({{"baseColorFactor", {0.2, 0.5, 0.9, 1}}, {"metallicFactor", 0.5}, {"roughnessFactor", 0.2}});
     },
     false, true},
    // The G-buffer holds t x tint (material_inputs.glsl's thickness).
    {"translucency tint",
     [](json& s) {
       s["materials"][0]["translucency"]["tint"] = {0.2, 1, 0.5};
     },
     false, true},
    {"translucency thickness",
     [](json& s) {
       s["materials"][0]["translucency"]["thickness"] = {{"value", 0.8}};
     },
     false, true},
    {"the camera", [](json& s) { s["camera"]["frame"]["azimuth"] = 60; }, false, true},
};

// Another camera and another key light direction: the frame after it draws both passes anew.
json decoy(json s) {
  s["camera"] = {{"frame", {{"azimuth", -70}, {"elevation", 40}}}};
  s["lights"][0]["direction"] = {0.9, -1, 0.4};
  return s;
}

class FrameReuse : public GpuTest {
 protected:
  RenderedFrame frame(const std::shared_ptr<const Model>& model, const json& scene) { return render(model, scene.dump()); }

  // Draws `before`, then `after` (which takes what it can of the first, and must look
  // otherwise), then a decoy, then `after` again from scratch; the two frames of `after` must
  // be equal.
  void expectReshadeEqualsScratch(const std::shared_ptr<const Model>& model, const json& before, const json& after, bool gbufferReused,
                                  bool shadowsReused) {
    const RenderedFrame drawn = frame(model, before);
    const RenderedFrame reshaded = frame(model, after);
    EXPECT_FALSE(reshaded.rgba == drawn.rgba) << "the change shows nothing: the test would prove nothing";
    EXPECT_EQ(reshaded.stats.gbufferReused, gbufferReused);
    EXPECT_EQ(reshaded.stats.shadowsReused, shadowsReused);
    frame(model, decoy(after));
    const RenderedFrame scratch = frame(model, after);
    EXPECT_FALSE(scratch.stats.gbufferReused);
    EXPECT_FALSE(scratch.stats.shadowsReused);
    EXPECT_TRUE(reshaded.rgba == scratch.rgba) << "the re-shaded frame differs from the frame drawn from scratch";
    ASSERT_EQ(reshaded.aovs.size(), scratch.aovs.size());
    for (size_t i = 0; i < reshaded.aovs.size(); ++i) EXPECT_TRUE(reshaded.aovs[i] == scratch.aovs[i]) << "AOV " << i;
  }
};

TEST_F(FrameReuse, EachChangeRedrawsOnlyThePassesThatReadIt) {
  const auto model = bunny();
  for (const Change& c : kChanges) {
    SCOPED_TRACE(c.what);
    json after = baseScene();
    c.apply(after);
    expectReshadeEqualsScratch(model, baseScene(), after, c.gbufferReused, c.shadowsReused);
  }
}

// The same of a textured glTF (textures bound through the material's slots), with its AOVs.
TEST_F(FrameReuse, ATexturedModelAndItsAovsReshadeAsDrawn) {
  Warnings warnings;
  const auto model = loadModelFile(assetsDir() + "/BoxTextured/BoxTextured.glb", warnings);
  json before = baseScene();
  before["output"]["aovs"] = {"albedo", "thickness", "translucency", "direct"};
  json after = before;
  after["materials"][0]["translucency"]["power"] = 12;
  after["lights"][1]["intensity"] = 40;
  expectReshadeEqualsScratch(model, before, after, true, true);
}

// The preview page's two sizes keep their G-buffers side by side.
TEST_F(FrameReuse, TwoSizesKeepTheirGbuffersSideBySide) {
  const auto model = bunny();
  json small = baseScene(), large = baseScene();
  large["output"].update({{"width", 128}, {"height", 128}, {"antialias", "fxaa"}});
  frame(model, small);
  frame(model, large);
  small["materials"][0]["translucency"]["power"] = 7;
  large["materials"][0]["translucency"]["power"] = 7;
  EXPECT_TRUE(frame(model, small).stats.gbufferReused);
  EXPECT_TRUE(frame(model, large).stats.gbufferReused);
}

// Another model at the same shape draws anew.
TEST_F(FrameReuse, AnotherModelDrawsAnew) {
  const auto first = bunny(), other = bunny();
  frame(first, baseScene());
  EXPECT_FALSE(frame(other, baseScene()).stats.gbufferReused);
  EXPECT_TRUE(frame(other, baseScene()).stats.gbufferReused);
}

// Blended surfaces (the forward pass, over the lit image) re-shade too: the forward pass
// depth-tests against a copy of the G-buffer's depth, which it writes, not the G-buffer's.
TEST_F(FrameReuse, BlendedSurfacesReshadeAsDrawn) {
  Warnings warnings;
  const auto coated = loadModelFile(assetsDir() + "/ClearCoatTest/ClearCoatTest.glb", warnings);
  json before = baseScene();
  before["materials"] = json::array();
  json after = before;
  after["output"]["exposure"] = 1;
  after["lights"][0]["intensity"] = 4;
  expectReshadeEqualsScratch(coated, before, after, true, true);
}

}  // namespace
}  // namespace lucent::test
