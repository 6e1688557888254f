// Numerical stability: degenerate parameters and geometry must give finite output everywhere.
#include <cmath>

#include <gtest/gtest.h>

#include "gpu_test.h"
#include "model/procedural_mesh.h"

namespace lucent::test {
namespace {

bool allFinite(const RenderedImage& img) {
  for (float v : img.rgba)
    if (!std::isfinite(v)) return false;
  for (const auto& [aov, data] : img.aovs)
    for (float v : data)
      if (!std::isfinite(v)) return false;
  return true;
}

std::string scene(const std::string& translucency, const std::string& lights, double scale) {
  const std::string s = std::to_string(scale);
  return R"({"model": {"uri": "x"}, "camera": {"frame": {"azimuth": 20}}, "lights": )" + lights +
         R"(, "materials": [{"match": "*", "roughnessFactor": 0.5, "translucency": )" + translucency +
         R"(}], "output": {"width": 48, "height": 48, "format": "exr", "aovs": ["translucency", "direct", "normal", "depth"]}})";
}

class StressGrid : public GpuTest {};

TEST_F(StressGrid, ParametersAndScalesStayFinite) {
  const std::vector<std::string> translucencies = {
      R"({"power": 0, "thickness": {"value": 1}})",
      R"({"power": 10000, "thickness": {"value": 1}})",
      R"({"distortion": 1e6, "thickness": {"value": 1}})",
      R"({"distortion": -1e6, "thickness": {"value": 1}})",
      R"({"distortion": -1, "power": 0.5, "thickness": {"value": 1}})",  // cancels L where N = L
  };
  for (double scale : {1e-4, 1.0, 1e6}) {
    auto model = sphereModel({0, 0, 0}, scale);
    const std::string r = std::to_string(scale), tiny = std::to_string(scale * 1e-6);
    const std::vector<std::string> lightSets = {
        R"([{"type": "point", "position": [0, 0, )" + r + R"(], "intensity": 10}])",  // on the surface
        R"([{"type": "point", "position": [0, 0, 0], "intensity": 10}])",             // inside
        R"([{"type": "point", "position": [0, 0, -)" + r + R"(], "intensity": 10, "range": )" + tiny + "}]",
        R"([{"type": "spot", "position": [0, )" + r + R"(, 0], "direction": [0, -1, 0], "outerConeAngle": 0.001, "intensity": 1e9}])",
        R"([{"type": "directional", "direction": [0, 0, 1], "intensity": 1e6}])",
    };
    for (const auto& t : translucencies)
      for (const auto& l : lightSets) {
        const RenderedFrame img = render(model, scene(t, l, scale));
        EXPECT_TRUE(allFinite(img)) << "scale " << scale << " translucency " << t << " lights " << l;
      }
  }
}

TEST_F(StressGrid, DegenerateGeometryStaysFinite) {
  auto model = std::make_shared<Model>(*sphereModel({0, 0, 0}, 1.0, 16));
  // Zero-length normals on every other vertex, and a few collapsed triangles.
  for (size_t i = 0; i < model->vertices.size(); i += 2) model->vertices[i].normal = glm::vec3(0);
  for (size_t t = 0; t + 2 < model->indices.size(); t += 30) model->indices[t + 1] = model->indices[t + 2] = model->indices[t];
  const RenderedFrame img =
      render(model, scene(R"({"thickness": {"value": 0.5}})", R"([{"type": "point", "position": [0, 0, -3], "intensity": 10}])", 1.0));
  EXPECT_TRUE(allFinite(img));
}

TEST_F(StressGrid, NoLightsAndNoTranslucencyRender) {
  auto model = sphereModel({0, 0, 0}, 1.0, 16);
  const RenderedFrame img = render(model, R"({"model": {"uri": "x"}, "lights": [], "output": {"width": 32, "height": 32}})");
  EXPECT_TRUE(allFinite(img));
  EXPECT_FALSE(img.stats.translucencyPath);
  EXPECT_EQ(img.stats.lightTilePairs, 0u);
}

TEST_F(StressGrid, SkipsTranslucencyWhereNoTileNeedsIt) {
  auto model = sphereModel({0, 0, 0}, 1.0, 32);
  const RenderedFrame opaque = render(model, R"({"model": {"uri": "x"}, "output": {"width": 64, "height": 64}})");
  EXPECT_FALSE(opaque.stats.translucencyPath);
  EXPECT_EQ(opaque.stats.tilesTranslucent, 0u);
  const RenderedFrame translucent = render(
      model,
      R"({"model": {"uri": "x"}, "materials": [{"match": "*", "translucency": {"thickness": {"value": 1}}}], "output": {"width": 64, "height": 64}})");
  EXPECT_TRUE(translucent.stats.translucencyPath);
  EXPECT_GT(translucent.stats.tilesTranslucent, 0u);
  EXPECT_EQ(translucent.stats.tilesTranslucent, translucent.stats.tilesShaded);
}

TEST_F(StressGrid, CullsLightsOutOfRangePerTile) {
  auto model = sphereModel({0, 0, 0}, 1.0, 32);
  const RenderedFrame img = render(model, R"({"model": {"uri": "x"}, "camera": {"position": [0, 0, 5], "target": [0, 0, 0]},
    "lights": [{"type": "point", "position": [1.2, 0, 0.5], "intensity": 5, "range": 0.6},
               {"type": "directional", "direction": [0, 0, -1]}],
    "output": {"width": 128, "height": 128}})");
  EXPECT_GT(img.stats.tilesShaded, 4u);
  // The directional light reaches every tile; the short-range point light only a few.
  EXPECT_LT(img.stats.lightTilePairs, 2 * img.stats.tilesShaded);
  EXPECT_GT(img.stats.lightTilePairs, img.stats.tilesShaded);
}

TEST_F(StressGrid, RerenderReusesGpuScene) {
  auto model = sphereModel({0, 0, 0}, 1.0, 16);
  render(model, R"({"model": {"uri": "x"}, "output": {"width": 32, "height": 32}})");
  const RenderedFrame second = render(
      model,
      R"({"model": {"uri": "x"}, "materials": [{"match": "*", "translucency": {"thickness": {"value": 1}}}], "output": {"width": 32, "height": 32}})");
  EXPECT_TRUE(second.stats.gpuSceneReused);
}

TEST_F(StressGrid, SameSceneGivesSameBits) {
  auto model = sphereModel({0, 0, 0}, 1.0, 24);
  const std::string s =
      R"({"model": {"uri": "x"}, "materials": [{"match": "*", "translucency": {"thickness": {"value": 0.6}}}], "output": {"width": 40, "height": 40, "antialias": "ssaa4"}})";
  EXPECT_EQ(render(model, s).rgba, render(model, s).rgba);
}

}  // namespace
}  // namespace lucent::test
