// Every test asset renders as a 512x512 thumbnail with defaults (or is refused naming its
// extension). Hostile glTF: hostile_gltf_test.cpp.
#include <algorithm>
#include <filesystem>

#include <gtest/gtest.h>

#include "gltf/gltf_loader.h"
#include "gpu_test.h"

namespace lucent::test {
namespace {

namespace fs = std::filesystem;

// Every model of tests/assets (tests/assets/README.md), named here rather than listed from
// the disk, so that test discovery reads no asset and a missing file is a failed test naming it.
const char* const kAssetModels[] = {
    "AnimatedMorphCube/AnimatedMorphCube.glb",
    "AnisotropyStrengthTest/AnisotropyStrengthTest.glb",
    "AttenuationTest/AttenuationTest.glb",
    "Box/Box.glb",
    "Box/glTF-Draco/Box.gltf",
    "Box/glTF/Box.gltf",
    "BoxTextured/BoxTextured.glb",
    "BoxTextured/glTF/BoxTextured.gltf",
    "CesiumMan/CesiumMan.glb",
    "CesiumMilkTruck/CesiumMilkTruck.glb",
    "ClearCoatTest/ClearCoatTest.glb",
    "Flower/Flower.glb",
    "GlassHurricaneCandleHolder/GlassHurricaneCandleHolder.glb",
    "IridescenceSuzanne/IridescenceSuzanne.glb",
    "LeePerrySmith/LeePerrySmith.glb",
    "MeshPrimitiveModes/MeshPrimitiveModes.gltf",
    "MetalRoughSpheresNoTextures/MetalRoughSpheresNoTextures.glb",
    "NormalTangentMirrorTest/NormalTangentMirrorTest.glb",
    "SheenCloth/SheenCloth.gltf",
    "SimpleInstancing/SimpleInstancing.glb",
    "SpecularTest/SpecularTest.glb",
    "StanfordBunny-144k/bunny-144k-meshopt.glb",
    "StanfordBunny-144k/bunny-144k.glb",
    "StanfordBunny-5k/bunny.glb",
    "Suzanne/Suzanne.gltf",
    "TextureSettingsTest/TextureSettingsTest.glb",
    "TextureTransformTest/TextureTransformTest.gltf",
    "TransmissionRoughnessTest/TransmissionRoughnessTest.glb",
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
    EXPECT_TRUE(msg.find("KHR_draco_mesh_compression") != std::string::npos || msg.find("EXT_meshopt_compression") != std::string::npos)
        << msg;
    return;
  }
  const RenderedFrame img = render(model, R"({"model": {"uri": "m"}, "output": {"width": 512, "height": 512}})");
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

TEST(ModelLoading, AMaterialExtensionTheRendererIgnoresIsNamedOnce) {
  // SheenCloth with its sheen renamed dispersion, an extension lucent does not draw.
  const std::string dir = assetsDir() + "/SheenCloth";
  const std::vector<uint8_t> file = DirectoryResolver(dir).read("SheenCloth.gltf");
  std::string text(file.begin(), file.end());
  for (size_t at; (at = text.find("KHR_materials_sheen")) != std::string::npos;) text.replace(at, 19, "KHR_materials_dispersion");
  Warnings w;
  loadModel(std::vector<uint8_t>(text.begin(), text.end()), "SheenCloth.gltf", DirectoryResolver(dir), w);
  size_t said = 0;
  for (const std::string& line : w.lines)
    if (line.find("KHR_materials_dispersion is not drawn; the material 'SheenClothMat' (0) is drawn without it") != std::string::npos)
      ++said;
  EXPECT_EQ(said, 1u);
  // Extensions that are drawn: AttenuationTest's volume and transmission on 16 materials,
  // SpecularTest's specular, TransmissionRoughnessTest's ior, ClearCoatTest's clear coat,
  // SheenCloth's sheen.
  for (const char* drawn :
       {"/AttenuationTest/AttenuationTest.glb", "/SpecularTest/SpecularTest.glb",
        "/TransmissionRoughnessTest/TransmissionRoughnessTest.glb", "/ClearCoatTest/ClearCoatTest.glb", "/SheenCloth/SheenCloth.gltf"}) {
    Warnings w2;
    loadModelFile(assetsDir() + drawn, w2);
    std::string said2;
    for (const std::string& line : w2.lines) said2 += line + "\n";
    EXPECT_EQ(said2.find("is not drawn"), std::string::npos) << drawn << ": " << said2;
  }
}

INSTANTIATE_TEST_SUITE_P(TestAssets, AssetThumbnails, ::testing::ValuesIn(kAssetModels), [](const auto& info) {
  std::string n = info.param;
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
});

}  // namespace
}  // namespace lucent::test
