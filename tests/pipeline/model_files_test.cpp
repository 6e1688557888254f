// The model files a command reads: each file read once while it is recent, its warnings said
// once, its failure every time, and read again once it changes.
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "pipeline/model_files.h"
#include "scratch_directory.h"

namespace lucent {
namespace {

namespace fs = std::filesystem;

// Box.gltf, its material pointing at a texture the file lacks: a model that loads with a warning.
fs::path boxWithAWarning(const fs::path& dir) {
  const fs::path box = fs::path(LUCENT_ASSETS_DIR) / "Box" / "glTF";
  fs::copy_file(box / "Box0.bin", dir / "Box0.bin");
  nlohmann::json gltf = nlohmann::json::parse(std::ifstream(box / "Box.gltf"));
  gltf["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 5}};
  std::ofstream(dir / "Box.gltf") << gltf.dump();
  return dir / "Box.gltf";
}

TEST(ModelFiles, AFileIsReadOnceAndItsWarningsAreSaidOnce) {
  test::ScratchDirectory scratch("lucent-model-files");
  const std::string path = boxWithAWarning(scratch.path()).string();
  ModelFiles models;
  Warnings first, second;
  const std::shared_ptr<const Model> a = models.load(path, std::nullopt, first);
  const std::shared_ptr<const Model> b = models.load(path, std::nullopt, second);
  EXPECT_EQ(a, b) << "one Model: the renderer keeps its GPU copy";
  ASSERT_EQ(first.lines.size(), 1u);
  EXPECT_NE(first.lines[0].find("texture 5 is missing"), std::string::npos) << first.lines[0];
  EXPECT_TRUE(second.lines.empty()) << "a batch says a model's warnings once";
}

TEST(ModelFiles, AChangedFileIsAnotherModel) {
  test::ScratchDirectory scratch("lucent-model-files");
  const fs::path path = boxWithAWarning(scratch.path());
  ModelFiles models;
  Warnings w;
  const std::shared_ptr<const Model> before = models.load(path.string(), std::nullopt, w);
  std::ofstream(path, std::ios::app) << "\n";  // the same glTF, one byte longer
  EXPECT_NE(models.load(path.string(), std::nullopt, w), before);
}

TEST(ModelFiles, EachPoseIsAModelOfItsOwn) {
  const std::string cube = (fs::path(LUCENT_ASSETS_DIR) / "AnimatedMorphCube" / "AnimatedMorphCube.glb").string();
  ModelFiles models;
  Warnings w;
  const std::shared_ptr<const Model> rest = models.load(cube, std::nullopt, w);
  const std::shared_ptr<const Model> posed = models.load(cube, AnimationTime{0, 0.5}, w);
  EXPECT_NE(posed, rest);
  EXPECT_EQ(models.load(cube, AnimationTime{0, 0.5}, w), posed);
}

TEST(ModelFiles, AFailureIsSaidEveryTime) {
  test::ScratchDirectory scratch("lucent-model-files");
  std::ofstream(scratch.path() / "bad.glb") << "not a model";
  ModelFiles models;
  Warnings w;
  for (int i = 0; i < 2; ++i) {
    EXPECT_THROW(models.load((scratch.path() / "bad.glb").string(), std::nullopt, w), InputError) << i;
    EXPECT_THROW(models.load((scratch.path() / "missing.glb").string(), std::nullopt, w), InputError) << i;
  }
}

TEST(ModelFiles, AModelFileIsNamedGlbOrGltf) {
  for (const char* model : {"a.glb", "dir/a.gltf", "A.GLB", "a.GLTF"}) EXPECT_TRUE(isModelFile(model)) << model;
  for (const char* other : {"scene.json", "a.glb.json", "glb", "a.obj"}) EXPECT_FALSE(isModelFile(other)) << other;
}

}  // namespace
}  // namespace lucent
