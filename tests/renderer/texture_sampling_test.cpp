// Texture filtering at minification: the mip level must follow the UV footprint of the
// pixel everywhere, also next to triangle edges. (On lavapipe a helper invocation reads
// zeros from storage buffers, so a UV computed from the material table had garbage
// derivatives there and picked mip levels that average the whole map.)
#include <cmath>
#include <filesystem>
#include <numbers>

#include <gtest/gtest.h>

#include "core/file_resolver.h"
#include "gpu_test.h"
#include "image/image_output.h"
#include "model/procedural_mesh.h"

namespace lucent::test {
namespace {

constexpr int kMap = 256, kStripe = 16;  // 16-texel stripes in u: every mip from level 5 on is grey

float stripe(double u) { return (static_cast<int>(std::floor(u * kMap)) / kStripe) % 2 == 0 ? 1.0f : 0.0f; }

TEST_F(GpuTest, ThicknessMapKeepsItsStripesNextToTriangleEdges) {
  namespace fs = std::filesystem;
  const ScratchDirectory scratch("lucent-texture-test");
  const fs::path& dir = scratch.path();
  std::vector<float> map(kMap * kMap);
  for (int y = 0; y < kMap; ++y)
    for (int x = 0; x < kMap; ++x) map[y * kMap + x] = stripe((x + 0.5) / kMap);
  writeFileAtomically((dir / "stripes.png").string(), encodeMap(map, kMap, ImageFormat::Png, 8));

  // Sphere UVs: u = phi / 2pi with n = (sin t sin phi, cos t, sin t cos phi). Seen from +z at
  // 128 px, the centre has about one texel a pixel: the stripes are resolved there.
  auto model = sphereModel({0, 0, 0}, 1.0, 64);
  const DirectoryResolver files(dir.string());
  const RenderedFrame img = render(model, R"({"model": {"uri": "m"}, "camera": {"position": [0, 0, 4], "target": [0, 0, 0], "yfov": 30},
    "materials": [{"match": "*", "translucency": {"thickness": {"texture": "stripes.png"}}}],
    "output": {"width": 128, "height": 128, "format": "exr", "antialias": "none", "aovs": ["position", "thickness"]}})",
                                   nullptr, &files);
  const std::vector<float>* position = nullptr;
  const std::vector<float>* thickness = nullptr;
  for (const auto& [aov, data] : img.aovs) (aov == Aov::Position ? position : thickness) = &data;
  size_t checked = 0, wrong = 0;
  for (size_t p = 0; p < size_t(img.width) * img.height; ++p) {
    const glm::dvec3 pos((*position)[p * 4], (*position)[p * 4 + 1], (*position)[p * 4 + 2]);
    if (img.rgba[p * 4 + 3] != 1.0f || std::abs(pos.x) > 0.5 || std::abs(pos.y) > 0.5) continue;
    const double phi = std::atan2(pos.x, pos.z), u = (phi < 0 ? phi + 2 * std::numbers::pi : phi) / (2 * std::numbers::pi);
    const double texel = u * kMap, intoStripe = std::fmod(texel, kStripe);
    if (intoStripe < 4 || intoStripe > kStripe - 4) continue;  // near a stripe's edge, filtering blends
    ++checked;
    if (std::abs((*thickness)[p * 4] - stripe(u)) > 0.1) ++wrong;
  }
  EXPECT_GT(checked, 1000u);
  EXPECT_EQ(wrong, 0u) << "of " << checked << " pixels inside a stripe";
}

// A renderer keeps a model's textures with the model, across requests; a thickness map the
// scene names is the file this request's files give, not the one an earlier request gave under
// the same name.
TEST_F(GpuTest, ASceneTextureIsTheRequestsOwnFile) {
  const ScratchDirectory dark("lucent-scene-texture-dark"), light("lucent-scene-texture-light");
  writeFileAtomically((dark.path() / "t.png").string(), encodeMap(std::vector<float>(64 * 64, 0.1f), 64, ImageFormat::Png, 8));
  writeFileAtomically((light.path() / "t.png").string(), encodeMap(std::vector<float>(64 * 64, 0.9f), 64, ImageFormat::Png, 8));
  const auto model = sphereModel({0, 0, 0}, 1.0, 32);
  const char* const scene = R"({"model": {"uri": "m"}, "camera": {"position": [0, 0, 4], "target": [0, 0, 0], "yfov": 30},
    "materials": [{"match": "*", "translucency": {"thickness": {"texture": "t.png"}}}],
    "output": {"width": 32, "height": 32, "format": "exr", "antialias": "none", "aovs": ["thickness"]}})";
  const DirectoryResolver darkFiles(dark.path().string()), lightFiles(light.path().string());
  const size_t centre = (16 * 32 + 16) * 4;
  EXPECT_NEAR(layer(render(model, scene, nullptr, &darkFiles), Aov::Thickness)[centre], 0.1, 0.01);
  EXPECT_NEAR(layer(render(model, scene, nullptr, &lightFiles), Aov::Thickness)[centre], 0.9, 0.01);
}

}  // namespace
// Khronos' TextureSettingsTest samples one image with several samplers (repeat, clamp, mirror):
// a row shows a green tick where its sampler is honoured and a red cross where it is not. The
// GPU texture was once kept by image alone, so the first sampler to use an image won for all,
// and four rows showed the cross (issue 26).
TEST_F(GpuTest, EachUseOfAnImageKeepsItsOwnSampler) {
  Warnings w;
  const auto model = loadModelFile(assetsDir() + "/TextureSettingsTest/TextureSettingsTest.glb", w);
  const RenderedFrame frame = render(model, R"({"model": {"uri": "m"}, "output": {"width": 256, "height": 256}})");
  size_t red = 0;
  for (size_t p = 0; p < frame.rgba.size(); p += 4) {
    const float* c = &frame.rgba[p];
    red += c[0] > 0.5f && c[1] < 0.25f && c[2] < 0.25f;
  }
  EXPECT_EQ(red, 0u) << "pixels of a red cross: a row's sampler was not the one its texture names";
}

}  // namespace lucent::test
