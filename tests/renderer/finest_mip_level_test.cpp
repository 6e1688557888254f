// The finest mip level a frame can sample (gpu/finest_mip_level.h): the bound's parts against
// their closed forms, and frames drawn from the levels it keeps against frames drawn from every
// level, the same model with the same cameras in the other order.
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

#include "gpu/finest_mip_level.h"
#include "gpu_test.h"
#include "image/image_output.h"
#include "model/procedural_mesh.h"
#include "scene/resolved_scene.h"

namespace lucent::test {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A flat quad in z = 0, `side` long, its TEXCOORD_0 over [0, uvSide]^2 (every corner at `uvSide`
// / 2 where `collapsed`), its TEXCOORD_1 all at one point.
Model quad(double side, double uvSide, bool collapsed = false) {
  Model m;
  const float s = float(side), u = float(uvSide);
  const glm::vec2 uvs[4] = {{0, 0}, {u, 0}, {u, u}, {0, u}};
  const glm::vec3 corners[4] = {{0, 0, 0}, {s, 0, 0}, {s, s, 0}, {0, s, 0}};
  for (int k = 0; k < 4; ++k) {
    Vertex v{};
    v.position = corners[k];
    v.uv0 = collapsed ? glm::vec2(u / 2) : uvs[k];
    v.uv1 = glm::vec2(0.25f);
    m.vertices.push_back(v);
  }
  m.indices = {0, 1, 2, 0, 2, 3};
  Primitive p;
  p.indexCount = 6;
  p.vertexCount = 4;
  m.primitives.push_back(p);
  return m;
}

// The one run of a model's first primitive.
UvCluster onlyCluster(const Model& m) {
  const std::vector<UvCluster> clusters = uvClustersOf(m, m.primitives[0]);
  EXPECT_EQ(clusters.size(), 1u);
  return clusters.empty() ? UvCluster{} : clusters[0];
}

TEST(FinestMipLevel, TheUvSpreadOfAFlatMapIsItsUvPerUnitLength) {
  const Model m = quad(2, 1);
  const UvCluster s = onlyCluster(m);
  EXPECT_NEAR(s.least[0], 0.5, 1e-12);  // 1 UV unit over 2 units of length
  EXPECT_EQ(s.least[1], 0);             // one point: samples level 0
  EXPECT_EQ(s.lo, glm::dvec3(0));
  EXPECT_EQ(s.hi, glm::dvec3(2, 2, 0));
  const Model stretched = [] {
    Model q = quad(1, 1);
    for (Vertex& v : q.vertices) v.uv0.y *= 8;  // 1 in u, 8 in v a unit: the largest spread
    return q;
  }();
  EXPECT_NEAR(onlyCluster(stretched).least[0], 8, 1e-9);
  EXPECT_EQ(onlyCluster(quad(1, 1, true)).least[0], 0);
}

TEST(FinestMipLevel, ATriangleOfNoAreaIsLeftOut) {
  Model m = quad(1, 1);
  for (Vertex& v : m.vertices) v.position.y = 0;  // every triangle a line: none draws a pixel
  EXPECT_TRUE(uvClustersOf(m, m.primitives[0]).empty());
}

// `count` copies of quad(1, uvSide) in one primitive, the copy k at z = zOf(k).
Model quads(int count, const std::function<double(int)>& uvSideOf, const std::function<float(int)>& zOf) {
  Model m;
  for (int k = 0; k < count; ++k) {
    const Model q = quad(1, uvSideOf(k));
    const auto first = uint32_t(m.vertices.size());
    for (Vertex v : q.vertices) {
      v.position.z = zOf(k);
      m.vertices.push_back(v);
    }
    for (uint32_t i : q.indices) m.indices.push_back(first + i);
  }
  Primitive p;
  p.indexCount = uint32_t(m.indices.size());
  p.vertexCount = uint32_t(m.vertices.size());
  m.primitives.push_back(p);
  return m;
}

TEST(FinestMipLevel, EachRunOfTrianglesHasItsOwnBoxAndSpread) {
  // 32 quads (64 triangles, one run) of 1 UV unit a unit at z = 0, then 32 of 4 at z = -10.
  const int half = int(kTrianglesPerUvCluster) / 2;
  Model m = quads(
      2 * half, [&](int k) { return k < half ? 1.0 : 4.0; }, [&](int k) { return k < half ? 0.0f : -10.0f; });
  const std::vector<UvCluster> clusters = uvClustersOf(m, m.primitives[0]);
  ASSERT_EQ(clusters.size(), 2u);
  EXPECT_NEAR(clusters[0].least[0], 1, 1e-9);
  EXPECT_NEAR(clusters[1].least[0], 4, 1e-9);
  EXPECT_EQ(clusters[0].lo.z, 0);
  EXPECT_EQ(clusters[1].hi.z, -10);
  m.indices.insert(m.indices.end(), 3, 0);  // one more triangle, of no area: no third run
  m.primitives[0].indexCount += 3;
  EXPECT_EQ(uvClustersOf(m, m.primitives[0]).size(), 2u);
}

TEST(FinestMipLevel, AnOrthographicViewSpansItsPixelsOverItsHeight) {
  Camera c;
  c.projection = Projection::Orthographic;
  c.ymag = 2;  // 4 units tall
  c.eye = {0, 0, 10};
  c.width = 64, c.height = 32;
  const SamplingView view{c.viewProjection(), 64, 32};
  EXPECT_NEAR(pixelDensity(view, glm::dmat4(1)).mostWithin({-1, -1, -1}, {1, 1, 1}), 8, 1e-9);  // 32 px over 4 units
  EXPECT_NEAR(pixelDensity(view, glm::scale(glm::dmat4(1), glm::dvec3(3))).mostWithin({-1, -1, -1}, {1, 1, 1}), 24, 1e-9);
}

TEST(FinestMipLevel, APerspectiveViewIsDensestAtItsCornersAndNearest) {
  Camera c;
  c.yfov = std::numbers::pi / 2;  // a 64 px square at 90 degrees: 32 px a unit at distance 1 on the axis
  c.eye = {0, 0, 0};
  c.width = c.height = 64;
  const SamplingView view{c.viewProjection(), 64, 64};
  // At depth 2: 16 px a unit on the axis; at a corner (tan 1 on both axes) the pixel's
  // gradient rows are 16 (1, 0, -+1) and 16 (0, 1, -+1), largest singular value 16 sqrt(3).
  const PixelDensity d = pixelDensity(view, glm::dmat4(1));
  EXPECT_NEAR(d.mostWithin({-0.1, -0.1, -2}, {0.1, 0.1, -2}), 16 * std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(d.mostWithin({-0.1, -0.1, -8}, {0.1, 0.1, -2}), 16 * std::sqrt(3.0), 1e-9);
  EXPECT_EQ(d.mostWithin({-1, -1, -1}, {1, 1, 1}), kInf);           // reaches the eye
  EXPECT_EQ(d.mostWithin(glm::dvec3(kInf), glm::dvec3(-kInf)), 0);  // no vertex
}

TEST(FinestMipLevel, TheLevelKeepsALevelAndAHalfOfMargin) {
  // 1/32 of the UV a pixel on a 1024 map is 32 texels a pixel, level 5; kept from level 3
  // (log2(32 / 2 sqrt 2) = 3.5).
  EXPECT_EQ(finestMipLevel(1.0 / 32, glm::mat3(1), 1024, 1024), 3u);
  EXPECT_EQ(finestMipLevel(1.0 / 32, glm::mat3(1), 1024, 256), 1u);                       // the shorter side: 8 texels a pixel
  const glm::mat3 tiled(glm::vec3(4, 0, 0), glm::vec3(0, 4, 0), glm::vec3(0.5, 0.5, 1));  // the map 4 times over
  EXPECT_EQ(finestMipLevel(1.0 / 32, tiled, 1024, 1024), 5u);
  const glm::mat3 turned(glm::vec3(0, 1, 0), glm::vec3(-1, 0, 0), glm::vec3(0, 0, 1));  // a quarter turn: the same scale
  EXPECT_EQ(finestMipLevel(1.0 / 32, turned, 1024, 1024), 3u);
  EXPECT_EQ(finestMipLevel(5.7 / 1024, glm::mat3(1), 1024, 1024), 1u);  // 5.7 texels a pixel: log2(5.7 / 2 sqrt 2) > 1
  EXPECT_EQ(finestMipLevel(5.6 / 1024, glm::mat3(1), 1024, 1024), 0u);
  EXPECT_EQ(finestMipLevel(0, glm::mat3(1), 1024, 1024), 0u);
  EXPECT_EQ(finestMipLevel(std::nan(""), glm::mat3(1), 1024, 1024), 0u);
  EXPECT_EQ(finestMipLevel(kInf, glm::mat3(1), 1024, 512), 9u);  // never sampled: the last level halved exactly, 2x1
  // Sides that are not powers of two: no finer than the last level they halve to exactly.
  EXPECT_EQ(finestMipLevel(1.0 / 32, glm::mat3(1), 1000, 1000), 3u);  // 31 texels a pixel; 1000 / 8 = 125
  EXPECT_EQ(finestMipLevel(1.0 / 8, glm::mat3(1), 1000, 1000), 3u);   // 125 texels a pixel, still 3
  EXPECT_EQ(finestMipLevel(1.0 / 8, glm::mat3(1), 999, 1024), 0u);
  // A transform that stretches one way 1e10 times the other: its smaller scale decides.
  const glm::mat3 stretched(glm::vec3(1e5f, 0, 0), glm::vec3(0, 1e-5f, 0), glm::vec3(0, 0, 1));
  EXPECT_EQ(finestMipLevel(1.0 / 32, stretched, 1024, 1024), 0u);
}

// A model's textured frames, drawn small then large by one GpuScene and large then small by
// another: each pair the same, though the first small frame keeps only its coarse levels and
// the large one after it replaces them.
class LeftOutLevels : public GpuTest {
 protected:
  struct Difference {
    float most = 0;
    size_t values = 0;  // that differ at all
  };
  // Over the beauty and every AOV.
  static Difference difference(const RenderedImage& a, const RenderedImage& b) {
    Difference d;
    auto add = [&](const std::vector<float>& x, const std::vector<float>& y) {
      for (size_t k = 0; k < x.size(); ++k) {
        const float e = std::abs(x[k] - y[k]);
        d.most = std::max(d.most, e);
        d.values += e > 0;
      }
    };
    add(a.rgba, b.rgba);
    for (size_t l = 0; l < a.aovs.size(); ++l) add(a.aovs[l].second, b.aovs[l].second);
    return d;
  }
  static std::string scene(int size) {
    return R"({"model": {"uri": "m"}, "camera": {"frame": {"azimuth": 30, "elevation": 20}},
      "output": {"width": )" +
           std::to_string(size) + R"(, "height": )" + std::to_string(size) + R"(, "format": "png"}})";
  }
  void expectTheSameFramesInEitherOrder(const std::string& file) {
    Warnings w;
    expectTheSameFramesInEitherOrder(loadModelFile(assetsDir() + "/" + file, w), loadModelFile(assetsDir() + "/" + file, w), scene);
  }
  // The same for two copies of a model, each frame's scene from `sceneOf(size)`.
  void expectTheSameFramesInEitherOrder(const std::shared_ptr<const Model>& smallFirst, const std::shared_ptr<const Model>& largeFirst,
                                        const std::function<std::string(int)>& sceneOf, const FileResolver* files = nullptr) {
    auto draw = [&](const std::shared_ptr<const Model>& m, int size) { return render(m, sceneOf(size), nullptr, files); };
    const RenderedFrame smallA = draw(smallFirst, kSmall), largeA = draw(smallFirst, kLarge);
    const RenderedFrame largeB = draw(largeFirst, kLarge), smallB = draw(largeFirst, kSmall);
    EXPECT_LT(smallA.stats.deviceTextureBytes, smallB.stats.deviceTextureBytes) << "the small frame left no level out";
    EXPECT_EQ(largeA.stats.deviceTextureBytes, largeB.stats.deviceTextureBytes) << "the large frame replaced its images";
    EXPECT_EQ(smallA.stats.decodedTextureBytes, smallB.stats.decodedTextureBytes);
    for (const auto& [a, b] : {std::pair(&smallA, &smallB), std::pair(&largeA, &largeB)}) {
      const Difference d = difference(*a, *b);
      EXPECT_EQ(d.values, 0u) << a->width << "^2: " << d.values << " values differ, by up to " << d.most;
    }
  }
  static constexpr int kSmall = 48, kLarge = 384;
};

TEST_F(LeftOutLevels, NormalTangentMirrorTest) { expectTheSameFramesInEitherOrder("NormalTangentMirrorTest/NormalTangentMirrorTest.glb"); }
TEST_F(LeftOutLevels, CesiumMilkTruck) { expectTheSameFramesInEitherOrder("CesiumMilkTruck/CesiumMilkTruck.glb"); }
TEST_F(LeftOutLevels, TextureTransformTest) { expectTheSameFramesInEitherOrder("TextureTransformTest/TextureTransformTest.gltf"); }

// A thickness map the scene names, 2050 texels a side of noise (2 x 1025: its levels halve
// exactly once, so that the small frame's bound, level 2, is held to level 1), on a sphere: its
// thickness layer and its image.
TEST_F(LeftOutLevels, ASceneMapWhoseSidesAreNotPowersOfTwo) {
  const ScratchDirectory scratch("lucent-levels-test");
  constexpr int kSide = 2050;
  std::vector<float> noise(size_t(kSide) * kSide);
  uint32_t state = 12345;
  for (float& v : noise) v = float((state = state * 1664525u + 1013904223u) >> 8) / float(1 << 24);
  writeFileAtomically((scratch.path() / "noise.png").string(), encodeMap(noise, kSide, ImageFormat::Png, 8));
  const DirectoryResolver files(scratch.path().string());
  auto sceneOf = [](int size) {
    return R"({"model": {"uri": "m"}, "camera": {"position": [0, 0, 4], "target": [0, 0, 0], "yfov": 30},
      "materials": [{"match": "*", "translucency": {"thickness": {"texture": "noise.png"}}}],
      "output": {"width": )" +
           std::to_string(size) + R"(, "height": )" + std::to_string(size) + R"(, "format": "exr", "aovs": ["thickness"]}})";
  };
  expectTheSameFramesInEitherOrder(sphereModel({0, 0, 0}, 1.0, 64), sphereModel({0, 0, 0}, 1.0, 64), sceneOf, &files);
}

}  // namespace
}  // namespace lucent::test
