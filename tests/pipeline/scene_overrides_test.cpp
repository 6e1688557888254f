// The command line's flags over a scene: merged into its JSON before the schema checks it, so a
// flag is held to its key's rules, and a problem with it names the flag.
#include <fstream>

#include <gtest/gtest.h>

#include "core/error.h"
#include "pipeline/scene_overrides.h"
#include "scratch_directory.h"

namespace lucent {
namespace {

using nlohmann::json;

const json kScene = {{"model", {{"uri", "m.glb"}}}, {"output", {{"width", 300}, {"height", 200}}}};

std::vector<std::string> pointersOf(const SceneOverrides& overrides, const json& scene) {
  try {
    overrides.parse(scene, "scene.json");
  } catch (const InputError& e) {
    std::vector<std::string> pointers;
    for (const Problem& p : e.problems()) pointers.push_back(p.pointer);
    return pointers;
  }
  return {};
}

TEST(SceneOverrides, AFlagIsMergedIntoTheScene) {
  SceneOverrides overrides;
  overrides.set("--width", "/output/width", 640);
  const SceneDescription s = overrides.parse(kScene, "scene.json");
  EXPECT_EQ(s.output.width, 640);
  EXPECT_EQ(s.output.height, 200) << "the scene's other keys stay";
}

TEST(SceneOverrides, AProblemWithAFlagNamesTheFlagAndOneWithTheSceneNamesTheFile) {
  SceneOverrides overrides;
  overrides.set("--width", "/output/width", -1);
  EXPECT_EQ(pointersOf(overrides, kScene), std::vector<std::string>{"--width"});
  json scene = kScene;
  scene["output"]["height"] = "tall";
  EXPECT_EQ(pointersOf(SceneOverrides{}, scene), std::vector<std::string>{"scene.json: /output/height"});
}

TEST(SceneOverrides, AReplacedKeyLosesTheScenesMembersAndOwnsTheProblemsBelowIt) {
  json scene = kScene;
  scene["environment"] = {{"uri", "sky.hdr"}, {"intensity", 2}};
  SceneOverrides none;
  none.setEnvironment("--environment", "none");
  EXPECT_FALSE(none.parse(scene, "scene.json").environment) << "null: no environment";
  SceneOverrides studio;
  studio.setEnvironment("--environment", "studio");
  const SceneDescription s = studio.parse(scene, "scene.json");
  ASSERT_TRUE(s.environment);
  EXPECT_EQ(*s.environment, EnvironmentDescription{}) << "the built-in studio, not the scene's file at its intensity";
  SceneOverrides wrong;
  wrong.replace("--environment", "/environment", json{{"uri", 3}});
  EXPECT_EQ(pointersOf(wrong, kScene), std::vector<std::string>{"--environment"});
}

TEST(SceneOverrides, ACameraFlagTurnsOnlyAFramingCamera) {
  SceneOverrides overrides;
  overrides.set("--azimuth", "/camera/frame/azimuth", 90);
  EXPECT_EQ(std::get<FramingCamera>(overrides.parse(kScene, "scene.json").camera).azimuth, 90);
  json scene = kScene;
  scene["camera"] = {{"position", {0, 0, 3}}, {"target", {0, 0, 0}}};
  EXPECT_EQ(pointersOf(overrides, scene), std::vector<std::string>{"--azimuth"});
}

TEST(SceneOverrides, TheEnvironmentFileIsReadBesideTheScenesOwnFiles) {
  test::ScratchDirectory scratch("lucent-overrides");
  std::filesystem::create_directories(scratch.path() / "scene");
  std::ofstream(scratch.path() / "sky.hdr") << "sky";
  std::ofstream(scratch.path() / "scene" / "t.png") << "map";
  SceneOverrides overrides;
  overrides.setEnvironment("--environment", (scratch.path() / "sky.hdr").string());
  const SceneDescription s = overrides.parse(kScene, "scene.json");
  const std::unique_ptr<FileResolver> files = overrides.files(std::make_unique<DirectoryResolver>((scratch.path() / "scene").string()));
  EXPECT_EQ(files->read(*s.environment->uri), std::vector<uint8_t>({'s', 'k', 'y'}));
  EXPECT_EQ(files->read("t.png"), std::vector<uint8_t>({'m', 'a', 'p'}));
  EXPECT_THROW(files->read("../sky.hdr"), InputError) << "the scene's own files stay in its folder";
}

}  // namespace
}  // namespace lucent
