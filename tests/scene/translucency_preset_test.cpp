// Translucency presets (scene.md, docs/presets.md): every name the schema admits has its
// parameters, each is a valid translucency object, and the keys a scene gives beside a preset
// override it as documented.
#include <gtest/gtest.h>

#include "core/error.h"
#include "scene/scene_description.h"

namespace lucent {
namespace {

using nlohmann::json;

json schema() { return json::parse(sceneSchemaText()); }

// A scene whose one material override carries `translucency`.
SceneDescription sceneWith(const json& translucency) {
  return parseSceneJson({{"model", {{"uri", "m.glb"}}}, {"materials", {{{"match", "*"}, {"translucency", translucency}}}}});
}

Translucency translucencyOf(const json& translucency) { return **sceneWith(translucency).materials[0].translucency; }

TEST(TranslucencyPreset, EveryNameTheSchemaAdmitsHasParameters) {
  const json preset = schema().at(json::json_pointer("/definitions/translucency/properties/preset"));
  std::vector<std::string> names, parameterised;
  for (const json& name : preset["enum"]) names.push_back(name);
  for (const auto& [name, _] : translucencyPresets().items()) parameterised.push_back(name);
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, parameterised);
  EXPECT_GE(names.size(), 5u);
}

// A preset written out as its own translucency object passes the schema, and names every
// parameter it fits, so that no default leaks into it unseen.
TEST(TranslucencyPreset, EachIsAValidTranslucencyObjectWithEveryFittedKey) {
  for (const auto& [name, parameters] : translucencyPresets().items()) {
    SCOPED_TRACE(name);
    EXPECT_NO_THROW(sceneWith(parameters));
    for (const char* key : {"power", "distortion", "ambient", "scale", "tint"}) EXPECT_TRUE(parameters.contains(key)) << key;
    // The bake's fitted keys: the occlusion law's reach and falloff, or the transmittance law's
    // mean free path (the fit chooses the law per medium, presets.md).
    const json& bake = parameters["thickness"]["bake"];
    const bool transmittance = bake.value("law", "occlusion") == "transmittance";
    for (const char* key : transmittance ? std::vector<const char*>{"meanFreePath"} : std::vector<const char*>{"maxDistance", "falloff"})
      EXPECT_TRUE(bake.contains(key)) << key;
    const Translucency viaName = translucencyOf({{"preset", name}});
    EXPECT_EQ(viaName, translucencyOf(parameters));
  }
}

TEST(TranslucencyPreset, KeysGivenBesideItReplaceItsOwn) {
  const json marble = translucencyPresets()["marble"];
  const Translucency t = translucencyOf({{"preset", "marble"}, {"power", 2}, {"tint", {1, 0, 0}}});
  EXPECT_EQ(t.power, 2);
  EXPECT_EQ(t.tint, glm::dvec3(1, 0, 0));
  EXPECT_EQ(t.distortion, marble["distortion"].get<double>());
  EXPECT_EQ(t.scale, marble["scale"].get<double>());
}

TEST(TranslucencyPreset, ABakeGivenBesideItMergesIntoItsBake) {
  const json marble = translucencyPresets()["marble"];
  const Translucency t = translucencyOf({{"preset", "marble"}, {"thickness", {{"bake", {{"samples", 256}, {"mode", "vertex"}}}}}});
  const auto& bake = std::get<ThicknessBake>(*t.thickness).settings;
  EXPECT_EQ(bake.samples, 256);
  EXPECT_EQ(bake.mode, bake::Mode::Vertex);
  EXPECT_EQ(bake.maxDistance, std::optional<double>(marble["thickness"]["bake"]["maxDistance"].get<double>()));
}

TEST(TranslucencyPreset, AnotherThicknessSourceReplacesItsBake) {
  const Translucency t = translucencyOf({{"preset", "skin"}, {"thickness", {{"value", 0.5}}}});
  ASSERT_TRUE(std::holds_alternative<ThicknessValue>(*t.thickness));
  EXPECT_EQ(std::get<ThicknessValue>(*t.thickness).value, glm::dvec3(0.5));
}

TEST(TranslucencyPreset, AnUnknownNameIsRefusedAtItsPointer) {
  try {
    sceneWith({{"preset", "jello"}});
    FAIL() << "an unknown preset was accepted";
  } catch (const InputError& e) {
    ASSERT_FALSE(e.problems().empty());
    EXPECT_EQ(e.problems()[0].pointer, "/materials/0/translucency/preset");
  }
}

}  // namespace
}  // namespace lucent
