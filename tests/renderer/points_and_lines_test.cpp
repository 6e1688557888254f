// glTF's points and lines (modes 0-3; shading.md "Points and lines"): every mode of
// MeshPrimitiveModes is kept, a point is a disc of the documented diameter and a line a band of
// the documented width (point_and_line_sizes.h), both facing the viewer without normals and
// shaded as shading.md says; a model of points alone is a model.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "environment/builtin_lighting.h"
#include "gpu_test.h"
#include "model/drawn_positions.h"
#include "model/procedural_mesh.h"
#include "shading_reference.h"

namespace lucent::test {
namespace {

TEST(PointsAndLinesLoading, EveryModeOfMeshPrimitiveModesIsKept) {
  Warnings w;
  const auto model = loadModelFile(assetsDir() + "/MeshPrimitiveModes/MeshPrimitiveModes.gltf", w);
  EXPECT_TRUE(w.lines.empty()) << w.lines.front();
  const PointsAndLines& pl = model->pointsAndLines;
  ASSERT_EQ(pl.points.size(), 1u);
  EXPECT_EQ(pl.points[0].indexCount, 7u);
  // LINES' 12 indices are 6 segments, LINE_LOOP's 7 are 7 (it closes), LINE_STRIP's 7 are 6.
  ASSERT_EQ(pl.lines.size(), 3u);
  EXPECT_EQ(pl.lines[0].indexCount, 12u);
  EXPECT_EQ(pl.lines[1].indexCount, 14u);
  EXPECT_EQ(pl.lines[2].indexCount, 12u);
  EXPECT_EQ(model->primitives.size(), 3u);  // the three triangle modes
  // The bounds hold the points, three units above the triangles: the framing shows them.
  EXPECT_GT(model->bounds.max.y, 3.0);
}

// One point at the origin, or one horizontal line through it, with the default material and
// no normals, seen head-on with an orthographic camera 2.4 units tall.
std::shared_ptr<Model> pointOrLine(bool line) {
  auto m = std::make_shared<Model>();
  m->materials.push_back(Material{"default"});
  Vertex v{};
  v.color = glm::vec4(1);
  v.thickness = glm::vec3(1);
  for (float x : line ? std::vector<float>{-1, 1} : std::vector<float>{0}) {
    v.position = {x, 0, 0};
    m->pointsAndLines.vertices.push_back(v);
    m->pointsAndLines.indices.push_back(static_cast<uint32_t>(m->pointsAndLines.indices.size()));
  }
  Primitive p;
  p.indexCount = static_cast<uint32_t>(m->pointsAndLines.indices.size());
  (line ? m->pointsAndLines.lines : m->pointsAndLines.points).push_back(p);
  updateBounds(*m);
  return m;
}

const char* const kHeadOn = R"({"model": {"uri": "m"}, "camera": {"position": [0, 0, 5], "target": [0, 0, 0], "projection": "orthographic",
  "ymag": 1.2}, "materials": [{"match": "*", "baseColorFactor": [0.8, 0.6, 0.4, 1], "metallicFactor": 0.2, "roughnessFactor": 0.6}],
  "output": {"width": 1024, "height": 1024, "format": "exr", "antialias": "none", "aovs": ["normal", "position", "albedo"]}})";

size_t covered(const RenderedFrame& img) {
  size_t n = 0;
  for (size_t p = 0; p < size_t(img.width) * img.height; ++p) n += img.rgba[p * 4 + 3] > 0.5f;
  return n;
}

// At 1024 x 1024 a point is 8 pixels across (max(2, 1024 / 128)): a disc of about pi 4^2 = 50
// pixels, not the 64 of the square Vulkan rasterises; its pixels face the viewer and are
// shaded as a surface of that normal.
TEST_F(GpuTest, APointIsADiscFacingTheViewer) {
  ResolvedScene scene;
  const RenderedFrame img = render(pointOrLine(false), kHeadOn, &scene);
  EXPECT_NEAR(double(covered(img)), std::numbers::pi * 16, 8.0);
  const auto &normal = layer(img, Aov::Normal), &position = layer(img, Aov::Position), &albedo = layer(img, Aov::Albedo);
  const reference::EnvironmentInputs studio{studioLighting(), brdfLut()};
  size_t checked = 0;
  for (size_t p = 0; p < size_t(img.width) * img.height; ++p) {
    if (img.rgba[p * 4 + 3] != 1.0f) continue;
    ++checked;
    EXPECT_NEAR(at(normal, p).z, 1.0, 1e-6);
    const reference::SurfaceInputs s{at(position, p), at(normal, p), at(albedo, p), glm::dvec3(0), glm::dvec3(0), 0.2, 0.6, 1};
    const glm::dvec3 expected = reference::shade(s, {}, scene, &studio).total();
    for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(img.rgba[p * 4 + ch] / expected[ch], 1.0, 1e-3) << "channel " << ch;
  }
  EXPECT_GT(checked, 30u);
}

// A line is max(1, 1024 / 256) = 4 pixels wide: 2 units of it, of the image's 2.4, are a band
// of 853 x 4 pixels.
TEST_F(GpuTest, ALineIsABandOfItsWidth) {
  const RenderedFrame img = render(pointOrLine(true), kHeadOn);
  const double length = 2.0 / 2.4 * 1024;
  EXPECT_NEAR(double(covered(img)), length * 4, length * 0.1);
  int rows = 0;
  for (int y = 0; y < img.height; ++y) rows += img.rgba[(size_t(y) * img.width + img.width / 2) * 4 + 3] > 0.5f;
  EXPECT_EQ(rows, 4);
}

}  // namespace
}  // namespace lucent::test
