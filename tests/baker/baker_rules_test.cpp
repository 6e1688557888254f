// The baker's rules besides the closed forms: determinism, escapes, overlap, dilation,
// degenerate input.
#include <atomic>
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "dilation.h"
#include "occluder_scene.h"
#include "shapes.h"
#include "thickness_baker.h"
#include "uv_layout.h"

namespace lucent::bake {
namespace {

Settings small(Mode mode) {
  Settings s;
  s.mode = mode;
  s.resolution = 64;
  s.samples = 32;
  return s;
}

TEST(Determinism, OneAndTwoThreadsGiveIdenticalMaps) {
  const Mesh mesh = test::uvSphere(1.0, 48, 24);
  const OccluderScene occluders(mesh);
  for (Falloff falloff : {Falloff::None, Falloff::Linear}) {
    Settings s = small(Mode::Texture);
    s.falloff = falloff;
    s.seed = 7;
    std::vector<float> maps[2];
    for (int threads : {1, 2}) {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
      maps[threads - 1] = bakeMaterial(mesh, occluders, 0, s).map;
    }
    ASSERT_EQ(maps[0].size(), maps[1].size());
    EXPECT_EQ(std::memcmp(maps[0].data(), maps[1].data(), maps[0].size() * sizeof(float)), 0);
  }
}

TEST(Determinism, TheSeedChangesTheMapAndOnlyTheSeed) {
  const Mesh mesh = test::uvSphere(1.0, 48, 24);
  const OccluderScene occluders(mesh);
  Settings s = small(Mode::Vertex);
  const std::vector<float> a = bakeMaterial(mesh, occluders, 0, s).vertexValues;
  const std::vector<float> b = bakeMaterial(mesh, occluders, 0, s).vertexValues;
  s.seed = 1;
  const std::vector<float> c = bakeMaterial(mesh, occluders, 0, s).vertexValues;
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(Escape, RaysLeavingAnOpenSheetCountAsThin) {
  const Mesh mesh = test::sheet(1.0, 8);
  const OccluderScene occluders(mesh);
  for (Falloff falloff : {Falloff::None, Falloff::Linear}) {
    Settings s = small(Mode::Vertex);
    s.falloff = falloff;
    for (float t : bakeMaterial(mesh, occluders, 0, s).vertexValues) EXPECT_EQ(t, 1.0f);
  }
}

TEST(Escape, NoRayEscapesAClosedMeshThroughItsEdges) {
  // A closed box of 2 x 2 quads a face: every ray crosses the far side near its shared
  // edges and vertices. With maxDistance far below the distance from any texel centre to
  // another face, nothing is within reach, and the escape test runs for every ray (forced
  // here: the bake skips it on closed meshes): t is exactly 0 unless a ray slipped through.
  const Mesh mesh = test::box(glm::dvec3(1, 1, 1), 2);
  const OccluderScene occluders(mesh);
  const UvLayout layout = rasterizeUvLayout(mesh, 0, 64);
  std::atomic<uint64_t> rays{0};
  Estimator e;
  e.samples = 4096;
  e.maxDistance = 1e-4;
  e.escapesPossible = true;
  const std::vector<glm::vec3> t = occluders.thickness(layout.points, e, rays);
  EXPECT_GT(rays.load(), 2 * 4096 * layout.points.size() - 1) << "every ray went on to the escape test";
  for (const glm::vec3& v : t) ASSERT_EQ(v, glm::vec3(0.0f));
}

TEST(Escape, OnlyClosedMeshesWithOutwardNormalsSkipTheEscapeTest) {
  EXPECT_TRUE(OccluderScene(test::box(glm::dvec3(1, 2, 3), 3)).closedFacingOut());
  EXPECT_TRUE(OccluderScene(test::uvSphere(1.0, 32, 16)).closedFacingOut());
  EXPECT_FALSE(OccluderScene(test::sheet(1.0, 4)).closedFacingOut());
  Mesh inward = test::uvSphere(1.0, 32, 16);
  for (glm::vec3& n : inward.normals) n = -n;
  const OccluderScene occluders(inward);
  EXPECT_FALSE(occluders.closedFacingOut());
  // Its rays leave the sphere: with nothing outside, every one escapes and counts as thin.
  for (float t : bakeMaterial(inward, occluders, 0, small(Mode::Vertex)).vertexValues) EXPECT_EQ(t, 1.0f);
}

TEST(Overlap, MirroredUvsFallBackToVertexModeInAuto) {
  const Mesh mirrored = test::mirroredUvSphere(1.0);
  const OccluderScene occluders(mirrored);
  const BakeResult r = bakeMaterial(mirrored, occluders, 0, small(Mode::Auto));
  EXPECT_EQ(r.mode, Mode::Vertex);
  EXPECT_GT(r.overlapFraction, 0.4);
  EXPECT_NE(r.reason.find("overlap"), std::string::npos) << r.reason;

  const Mesh plain = test::uvSphere(1.0);
  const OccluderScene plainOccluders(plain);
  const BakeResult p = bakeMaterial(plain, plainOccluders, 0, small(Mode::Auto));
  EXPECT_EQ(p.mode, Mode::Texture);
  EXPECT_LT(p.overlapFraction, 1e-3) << "seams inside an island must not count as overlap";
}

TEST(UvLayout, CoordinatesOutsideTheUnitSquareWrapAsTheRepeatSamplerReadsThem) {
  const Mesh mesh = test::box(glm::dvec3(1, 0.5, 1), 4);
  const UvLayout plain = rasterizeUvLayout(mesh, 0, 64);
  for (glm::vec2 shift : {glm::vec2(1, 0), glm::vec2(-2, 3)}) {
    Mesh shifted = mesh;
    for (glm::vec2& uv : shifted.uvs) uv += shift;
    const UvLayout wrapped = rasterizeUvLayout(shifted, 0, 64);
    ASSERT_EQ(wrapped.points.size(), plain.points.size());
    for (size_t t = 0; t < plain.texelPoint.size(); ++t) EXPECT_EQ(wrapped.texelPoint[t] >= 0, plain.texelPoint[t] >= 0) << t;
    EXPECT_EQ(wrapped.overlappingTexels, 0u);
  }
  // A triangle wider than the whole map covers it more than once: it overlaps itself.
  Mesh wide = mesh;
  for (glm::vec2& uv : wide.uvs) uv *= 3.0f;
  EXPECT_GT(rasterizeUvLayout(wide, 0, 64).overlapFraction(), 0.5);
}

TEST(Dilation, NoEmptyTexelWithinDilateOfACoveredOne) {
  const int n = 64, passes = 3;
  std::vector<float> map(n * n, 0.0f);
  std::vector<uint8_t> filled(n * n, 0);
  for (int y = 20; y < 30; ++y)
    for (int x = 10; x < 40; ++x) map[y * n + x] = 0.5f, filled[y * n + x] = 1;
  dilate(map, filled, n, passes);
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      const int dx = std::max({10 - x, x - 39, 0}), dy = std::max({20 - y, y - 29, 0});
      const bool near = std::max(dx, dy) <= passes;
      EXPECT_EQ(bool(filled[y * n + x]), near) << x << "," << y;
      EXPECT_EQ(map[y * n + x], near ? 0.5f : 0.0f) << x << "," << y;
    }
  }
}

TEST(Dilation, BakedMapsFillTheRingAroundEveryIsland) {
  const Mesh mesh = test::box(glm::dvec3(1, 0.2, 1), 4);
  const OccluderScene occluders(mesh);
  Settings s = small(Mode::Texture);
  s.dilate = 2;
  const BakeResult r = bakeMaterial(mesh, occluders, 0, s);
  const UvLayout layout = rasterizeUvLayout(mesh, 0, s.resolution);
  // Every texel within 2 of a covered one holds a value in (0, 1]: the box is thin, so t > 0.
  const int n = s.resolution;
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      bool near = false;
      for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) near |= layout.texelPoint[((y + dy + n) % n) * n + (x + dx + n) % n] >= 0;
      if (near) {
        EXPECT_GT(r.map[y * n + x], 0.0f) << x << "," << y;
      }
    }
  }
}

TEST(Degenerate, ZeroAreaTrianglesAndZeroNormalsGiveNoNaN) {
  Mesh mesh = test::uvSphere(1.0, 16, 8);
  for (size_t i = 0; i < mesh.normals.size(); i += 3) mesh.normals[i] = glm::vec3(0);
  const uint32_t v = static_cast<uint32_t>(mesh.positions.size());
  mesh.positions.insert(mesh.positions.end(), 3, glm::vec3(0.1f));  // a triangle collapsed to a point
  mesh.normals.insert(mesh.normals.end(), 3, glm::vec3(0));
  mesh.uvs.insert(mesh.uvs.end(), {glm::vec2(0.1f), glm::vec2(0.2f, 0.1f), glm::vec2(0.1f, 0.2f)});
  mesh.indices.insert(mesh.indices.end(), {v, v + 1, v + 2});
  mesh.uvs[mesh.indices[0]] = mesh.uvs[mesh.indices[1]] = mesh.uvs[mesh.indices[2]];  // and one zero-area in UV
  mesh.primitives[0].indexCount = static_cast<uint32_t>(mesh.indices.size());
  const OccluderScene occluders(mesh);
  for (Mode mode : {Mode::Texture, Mode::Vertex}) {
    const BakeResult r = bakeMaterial(mesh, occluders, 0, small(mode));
    for (float t : mode == Mode::Texture ? r.map : r.vertexValues) {
      ASSERT_TRUE(std::isfinite(t) && t >= 0 && t <= 1);
    }
  }
}

TEST(BadInput, ABakeOverItsRayBudgetIsRefusedBeforeTracing) {
  const Mesh mesh = test::uvSphere(1.0, 32, 16);
  const OccluderScene occluders(mesh);
  for (Mode mode : {Mode::Texture, Mode::Vertex}) {
    Settings s = small(mode);
    s.samples = 65536;
    s.maxRays = 1'000'000;
    try {
      bakeMaterial(mesh, occluders, 0, s);
      FAIL() << modeName(mode);
    } catch (const BakeError& e) {
      EXPECT_TRUE(e.overBudget);
      EXPECT_EQ(e.field, "samples");
    }
    s.samples = 8;
    EXPECT_NO_THROW(bakeMaterial(mesh, occluders, 0, s));
  }
}

TEST(BadInput, NoTrianglesAndSettingsOutOfRangeAreErrors) {
  Mesh empty;
  empty.primitives = {{0, 0, 0, true}};
  const OccluderScene none(empty);
  EXPECT_THROW(bakeMaterial(empty, none, 0, small(Mode::Auto)), BakeError);
  const Mesh mesh = test::sheet(1.0, 2);
  const OccluderScene occluders(mesh);
  Settings s = small(Mode::Auto);
  s.resolution = 8;
  EXPECT_THROW(bakeMaterial(mesh, occluders, 0, s), BakeError);
  s = small(Mode::Auto);
  s.samples = 0;
  EXPECT_THROW(bakeMaterial(mesh, occluders, 0, s), BakeError);
  s = small(Mode::Texture);
  Mesh noUv = mesh;
  noUv.primitives[0].hasUv = false;
  try {
    bakeMaterial(noUv, occluders, 0, s);
    FAIL();
  } catch (const BakeError& e) {
    EXPECT_EQ(e.field, "mode");
  }
  EXPECT_EQ(bakeMaterial(noUv, occluders, 0, small(Mode::Auto)).mode, Mode::Vertex);
}

}  // namespace
}  // namespace lucent::bake
