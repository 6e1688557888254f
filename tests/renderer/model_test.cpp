// Every test asset renders as a 512x512 thumbnail with defaults (or is refused naming its
// extension); hostile glTF gets a clear error, never a crash.
#include <filesystem>
#include <cstring>
#include <fstream>
#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gpu_test.h"
#include "resolved_scene.h"
#include "texture_decode.h"

namespace lucent::test {
namespace {

namespace fs = std::filesystem;

// Every model of tests/assets (tests/assets/README.md), named here rather than listed from
// the disk, so that test discovery reads no asset and a missing file is a failed test naming it.
const char* const kAssetModels[] = {
    "AnimatedMorphCube/AnimatedMorphCube.glb",
    "AttenuationTest/AttenuationTest.glb",
    "Box/Box.glb",
    "Box/glTF-Draco/Box.gltf",
    "Box/glTF/Box.gltf",
    "BoxTextured/BoxTextured.glb",
    "BoxTextured/glTF/BoxTextured.gltf",
    "CesiumMan/CesiumMan.glb",
    "CesiumMilkTruck/CesiumMilkTruck.glb",
    "Flower/Flower.glb",
    "GlassHurricaneCandleHolder/GlassHurricaneCandleHolder.glb",
    "LeePerrySmith/LeePerrySmith.glb",
    "MeshPrimitiveModes/MeshPrimitiveModes.gltf",
    "MetalRoughSpheresNoTextures/MetalRoughSpheresNoTextures.glb",
    "NormalTangentMirrorTest/NormalTangentMirrorTest.glb",
    "SheenCloth/SheenCloth.gltf",
    "StanfordBunny-144k/bunny-144k-meshopt.glb",
    "StanfordBunny-144k/bunny-144k.glb",
    "StanfordBunny-5k/bunny.glb",
    "Suzanne/Suzanne.gltf",
    "TextureTransformTest/TextureTransformTest.gltf",
    "TriangleWithoutIndices/TriangleWithoutIndices.gltf",
};

class AssetThumbnails : public GpuTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(AssetThumbnails, RendersWithPlausibleCoverage) {
  const std::string path = assetsDir() + "/" + GetParam();
  ASSERT_TRUE(fs::is_regular_file(path)) << path << " is missing";
  Warnings w;
  std::shared_ptr<const Model> model;
  try {
    model = loadModelFile(path, w);
  } catch (const InputError& e) {
    // Only compressed geometry may be refused, and the message must name the extension.
    const std::string msg = e.what();
    EXPECT_TRUE(msg.find("KHR_draco_mesh_compression") != std::string::npos || msg.find("EXT_meshopt_compression") != std::string::npos) << msg;
    return;
  }
  const RenderedImage img = render(model, R"({"model": {"uri": "m"}, "output": {"width": 512, "height": 512}})");
  size_t covered = 0, lit = 0;
  for (size_t p = 0; p < size_t(img.width) * img.height; ++p) {
    if (img.rgba[p * 4 + 3] > 0.5f) {
      ++covered;
      if (img.rgba[p * 4] + img.rgba[p * 4 + 1] + img.rgba[p * 4 + 2] > 0.02f) ++lit;
    }
  }
  const double coverage = double(covered) / (512.0 * 512.0);
  EXPECT_GT(coverage, 0.03) << path;
  EXPECT_LT(coverage, 0.95) << path;
  EXPECT_GT(double(lit) / std::max<size_t>(covered, 1), 0.15) << path << ": mostly black";
}

INSTANTIATE_TEST_SUITE_P(TestAssets, AssetThumbnails, ::testing::ValuesIn(kAssetModels), [](const auto& info) {
  std::string n = info.param;
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
});

// ---- hostile input

std::string boxGltf() {
  const auto bytes = readFile(assetsDir() + "/Box/glTF/Box.gltf");
  return std::string(bytes.begin(), bytes.end());
}

void expectInputError(const std::vector<uint8_t>& bytes, const std::string& needle, const FileResolver& files) {
  Warnings w;
  try {
    loadModel(bytes, "hostile.gltf", files, w);
    FAIL() << "accepted; expected an error mentioning " << needle;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

std::vector<uint8_t> bytesOf(const std::string& s) { return {s.begin(), s.end()}; }

TEST(HostileGltf, TruncatedGlbAtEveryLength) {
  const auto glb = readFile(assetsDir() + "/Box/Box.glb");
  DirectoryResolver files(assetsDir() + "/Box");
  for (size_t len : {size_t(0), size_t(3), size_t(12), size_t(19), size_t(20), size_t(100), glb.size() / 2, glb.size() - 1}) {
    Warnings w;
    std::vector<uint8_t> cut(glb.begin(), glb.begin() + len);
    EXPECT_THROW(loadModel(cut, "cut.glb", files, w), InputError) << len;
  }
}

TEST(HostileGltf, RandomBytes) {
  DirectoryResolver files(assetsDir());
  std::mt19937 rng(7);
  for (int i = 0; i < 50; ++i) {
    std::vector<uint8_t> junk(1 + rng() % 4096);
    for (auto& b : junk) b = static_cast<uint8_t>(rng());
    if (i % 2) std::memcpy(junk.data(), "glTF", std::min<size_t>(4, junk.size()));
    Warnings w;
    EXPECT_THROW(loadModel(junk, "junk.glb", files, w), InputError);
  }
}

TEST(HostileGltf, IndexOutOfRange) {
  nlohmann::json g = nlohmann::json::parse(boxGltf());
  // Point the index accessor at the normals' bytes: float bit patterns make huge indices.
  g["accessors"][0]["bufferView"] = 1;
  g["accessors"][0]["byteOffset"] = 2;  // the high halves of the floats: 0x3f80 = 16256
  g["accessors"][0]["count"] = 36;
  DirectoryResolver files(assetsDir() + "/Box/glTF");
  expectInputError(bytesOf(g.dump()), "out of range", files);
}

TEST(HostileGltf, AccessorPastItsBuffer) {
  nlohmann::json g = nlohmann::json::parse(boxGltf());
  g["accessors"][1]["byteOffset"] = 100000;
  DirectoryResolver files(assetsDir() + "/Box/glTF");
  expectInputError(bytesOf(g.dump()), "past the end", files);
}

TEST(HostileGltf, PathEscapesAndSchemesAreRefused) {
  for (const char* uri : {"../../etc/passwd", "/etc/passwd", "file:///etc/passwd", "http://example.com/x.bin", "a/../../x.bin"}) {
    nlohmann::json g = nlohmann::json::parse(boxGltf());
    g["buffers"][0]["uri"] = uri;
    DirectoryResolver files(assetsDir() + "/Box/glTF");
    Warnings w;
    EXPECT_THROW(loadModel(bytesOf(g.dump()), "escape.gltf", files, w), InputError) << uri;
  }
}

TEST(HostileGltf, NonFinitePositionsAreDroppedWithAWarning) {
  nlohmann::json g = nlohmann::json::parse(boxGltf());
  // A tiny data: buffer with one NaN triangle and one good triangle.
  const float v[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, NAN, 0, 0, 1, 1, 0, 0, 1, 1};
  std::string raw(reinterpret_cast<const char*>(v), sizeof(v));
  static const char* b64 = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string enc;
  for (size_t i = 0; i < raw.size(); i += 3) {
    uint32_t n = uint8_t(raw[i]) << 16 | (i + 1 < raw.size() ? uint8_t(raw[i + 1]) << 8 : 0) | (i + 2 < raw.size() ? uint8_t(raw[i + 2]) : 0);
    enc += b64[n >> 18 & 63];
    enc += b64[n >> 12 & 63];
    enc += i + 1 < raw.size() ? b64[n >> 6 & 63] : '=';
    enc += i + 2 < raw.size() ? b64[n & 63] : '=';
  }
  nlohmann::json m = {{"asset", {{"version", "2.0"}}},
                      {"buffers", {{{"byteLength", sizeof(v)}, {"uri", "data:application/octet-stream;base64," + enc}}}},
                      {"bufferViews", {{{"buffer", 0}, {"byteLength", sizeof(v)}}}},
                      {"accessors", {{{"bufferView", 0}, {"componentType", 5126}, {"count", 6}, {"type", "VEC3"}}}},
                      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}}}}}}},
                      {"nodes", {{{"mesh", 0}}}},
                      {"scenes", {{{"nodes", {0}}}}}};
  DirectoryResolver files(assetsDir());
  Warnings w;
  auto model = loadModel(bytesOf(m.dump()), "nan.gltf", files, w);
  EXPECT_EQ(model->triangleCount(), 1u);
  ASSERT_FALSE(w.lines.empty());
  EXPECT_NE(w.lines[0].find("NaN"), std::string::npos);
}

TEST(HostileGltf, NodeCycleIsAnError) {
  nlohmann::json g = nlohmann::json::parse(boxGltf());
  g["nodes"][0]["children"] = {1};
  g["nodes"][1]["children"] = {0};
  DirectoryResolver files(assetsDir() + "/Box/glTF");
  expectInputError(bytesOf(g.dump()), "deeper than", files);
}

TEST(HostileGltf, NoTrianglesIsAnError) {
  nlohmann::json g = nlohmann::json::parse(boxGltf());
  g["meshes"][0]["primitives"][0]["mode"] = 0;  // points
  DirectoryResolver files(assetsDir() + "/Box/glTF");
  expectInputError(bytesOf(g.dump()), "no triangles", files);
}

TEST(HostileGltf, ImageClaimingHugeSizeIsRefusedBeforeDecoding) {
  // A PNG header claiming 100000 x 100000 pixels and nothing else.
  std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R',
                              0, 1, 0x86, 0xa0, 0, 1, 0x86, 0xa0, 8, 6, 0, 0, 0, 0, 0, 0, 0};
  uint64_t budget = 1ull << 30;
  EXPECT_THROW(decodeImage(png, "bomb.png", TextureLimits{}, budget), InputError);
  EXPECT_EQ(budget, 1ull << 30);
}

class HostileRender : public GpuTest {};

TEST_F(HostileRender, TextureOfUndrawnMaterialIsNeverDecoded) {
  // BoxTextured's image replaced by garbage: fine as long as no drawn material uses it.
  nlohmann::json g = nlohmann::json::parse([] {
    auto b = readFile(assetsDir() + "/BoxTextured/glTF/BoxTextured.gltf");
    return std::string(b.begin(), b.end());
  }());
  g["images"][0]["uri"] = "data:image/png;base64,AAAA";
  g["materials"].push_back(g["materials"][0]);
  g["materials"][0].erase("pbrMetallicRoughness");  // the drawn material no longer samples it
  DirectoryResolver files(assetsDir() + "/BoxTextured/glTF");
  Warnings w;
  auto model = loadModel(bytesOf(g.dump()), "garbage-image.gltf", files, w);
  EXPECT_EQ(model->materials.size(), 2u);
  const RenderedImage img = render(model, R"({"model": {"uri": "m"}, "output": {"width": 64, "height": 64}})");
  EXPECT_EQ(img.stats.decodedTextureBytes, 0u);
  // Drawing the material that samples it gives a clear error instead.
  nlohmann::json drawn = g;
  drawn["meshes"][0]["primitives"][0]["material"] = 1;
  auto bad = loadModel(bytesOf(drawn.dump()), "garbage-image.gltf", files, w);
  EXPECT_THROW(render(bad, R"({"model": {"uri": "m"}, "output": {"width": 64, "height": 64}})"), InputError);
}

}  // namespace
}  // namespace lucent::test
