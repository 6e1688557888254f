// The re-shade (renderer/gpu/frame_reuse.h): a frame that takes the G-buffer or the shadow
// maps a frame before it drew must be the same image, byte for byte, as the same scene drawn
// from scratch; and it takes them only where the scene changed nothing those passes read.
#include <cstddef>
#include <cstring>
#include <set>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "gpu/frame_reuse.h"
#include "gpu_test.h"
#include "scene/resolved_scene.h"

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
    EXPECT_EQ(reshaded.stats.shadowsReused, shadowsReused && reshaded.stats.shadowViews > 0);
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

// The preview page's two sizes keep their G-buffers side by side, and each re-shades as
// drawn; SSAA's twice-sized G-buffer too.
TEST_F(FrameReuse, TwoSizesKeepTheirGbuffersSideBySide) {
  const auto model = bunny();
  json small = baseScene(), large = baseScene();
  large["output"].update({{"width", 128}, {"height", 128}, {"antialias", "ssaa4"}});
  frame(model, small);
  frame(model, large);
  small["materials"][0]["translucency"]["power"] = 7;
  large["materials"][0]["translucency"]["power"] = 7;
  const RenderedFrame smallReshaded = frame(model, small), largeReshaded = frame(model, large);
  EXPECT_TRUE(smallReshaded.stats.gbufferReused);
  EXPECT_TRUE(largeReshaded.stats.gbufferReused);
  frame(model, decoy(small));
  frame(model, decoy(large));
  EXPECT_TRUE(frame(model, small).rgba == smallReshaded.rgba);
  EXPECT_TRUE(frame(model, large).rgba == largeReshaded.rgba);
}

// Points and lines, drawn by the G-buffer pass at their own sizes, re-shade as drawn.
TEST_F(FrameReuse, PointsAndLinesReshadeAsDrawn) {
  Warnings warnings;
  const auto modes = loadModelFile(assetsDir() + "/MeshPrimitiveModes/MeshPrimitiveModes.gltf", warnings);
  json before = baseScene();
  before["materials"] = json::array();
  json after = before;
  after["lights"][0]["intensity"] = 6;
  after["output"]["background"] = {0.2, 0.1, 0.1, 1};
  expectReshadeEqualsScratch(modes, before, after, true, true);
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
  const ResolvedScene resolved = resolveScene(parseScene(before.dump()), *coated);
  bool anyBlended = false;
  for (const Primitive& p : coated->primitives) anyBlended = anyBlended || drawnBlended(p, resolved.materials[p.material].base);
  ASSERT_TRUE(anyBlended) << "the test needs blended surfaces";
  json after = before;
  after["output"]["exposure"] = 1;
  after["lights"][0]["intensity"] = 4;
  expectReshadeEqualsScratch(coated, before, after, true, true);
}

// The 4-byte words of [offset, offset + bytes).
std::set<size_t> words(size_t offset, size_t bytes) {
  std::set<size_t> w;
  for (size_t i = offset / 4; i < (offset + bytes) / 4; ++i) w.insert(i);
  return w;
}

template <typename T>
T withWordChanged(T value, size_t word) {
  uint32_t bits;
  std::memcpy(&bits, reinterpret_cast<const char*>(&value) + word * 4, 4);
  bits ^= 0x00400001u;  // a float's mantissa and an int's low bit alike
  std::memcpy(reinterpret_cast<char*>(&value) + word * 4, &bits, 4);
  return value;
}

#define FIELD(T, f) words(offsetof(T, f), sizeof(T::f))

// Every word of a material, changed alone, changes the G-buffer key but for the words that
// gbufferMaterial names as only the lighting's, and the shadow key but for those and the words
// casterMaterial names: a field added to MaterialData is in both keys until it is named.
TEST(FrameReuseKeys, EveryMaterialWordIsInTheKeysButTheNamedOnes) {
  using M = gpu::MaterialData;
  std::set<size_t> lighting;
  for (const auto& f : {FIELD(M, translucency), FIELD(M, wrap), FIELD(M, diffuseScale), FIELD(M, unlit)})
    lighting.insert(f.begin(), f.end());
  std::set<size_t> look = lighting;
  for (const auto& f : {words(offsetof(M, baseColorFactor), 12), FIELD(M, emissive), FIELD(M, metallic), FIELD(M, roughness),
                        FIELD(M, tint), FIELD(M, thickness)})
    look.insert(f.begin(), f.end());
  const gpu::FrameData frame{};
  const std::vector<gpu::ShadowView> views(1);
  const std::vector<bool> blended = {false};
  const M base;
  for (size_t w = 0; w < sizeof(M) / 4; ++w) {
    SCOPED_TRACE("MaterialData word " + std::to_string(w));
    const M changed = withWordChanged(base, w);
    EXPECT_EQ(gbufferInputs(1, frame, {changed}, blended) != gbufferInputs(1, frame, {base}, blended), !lighting.count(w));
    EXPECT_EQ(shadowInputs(1, views, {changed}, blended) != shadowInputs(1, views, {base}, blended), !look.count(w));
  }
}

// Every word of the frame's constants changes the G-buffer key but the lighting's: its
// ambient, light count and distance floor, and environment.
TEST(FrameReuseKeys, EveryFrameWordIsInTheGbufferKeyButTheLightings) {
  using F = gpu::FrameData;
  std::set<size_t> lighting;
  for (const auto& f :
       {FIELD(F, ambient), FIELD(F, minLightDistanceSq), FIELD(F, lightCount), FIELD(F, environment), FIELD(F, irradianceSh)})
    lighting.insert(f.begin(), f.end());
  const F base{};
  const std::vector<gpu::MaterialData> materials(1);
  for (size_t w = 0; w < sizeof(F) / 4; ++w) {
    SCOPED_TRACE("FrameData word " + std::to_string(w));
    EXPECT_EQ(gbufferInputs(1, withWordChanged(base, w), materials, {false}) != gbufferInputs(1, base, materials, {false}),
              !lighting.count(w));
  }
  // And every word of a shadow view the shadow key; the scene and the blended primitives both.
  const std::vector<gpu::ShadowView> views(2);
  for (size_t w = 0; w < sizeof(gpu::ShadowView) / 4; ++w)
    EXPECT_NE(shadowInputs(1, {views[0], withWordChanged(views[1], w)}, materials, {false}), shadowInputs(1, views, materials, {false}));
  EXPECT_NE(gbufferInputs(2, base, materials, {false}), gbufferInputs(1, base, materials, {false}));
  EXPECT_NE(gbufferInputs(1, base, materials, {true}), gbufferInputs(1, base, materials, {false}));
  EXPECT_NE(shadowInputs(2, views, materials, {false}), shadowInputs(1, views, materials, {false}));
  EXPECT_NE(shadowInputs(1, views, materials, {true}), shadowInputs(1, views, materials, {false}));
}

}  // namespace
}  // namespace lucent::test
