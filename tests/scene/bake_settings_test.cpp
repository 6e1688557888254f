// One source for every bake setting: the table of bake_settings.h, which the scene, `lucent bake`'s
// flags, the service's query and the baker's check read, states the schema's names, kinds,
// ranges and defaults; and a value is read the same from a scene as from a flag.
#include <gtest/gtest.h>

#include <limits>
#include <set>

#include "core/bake_settings.h"
#include "core/error.h"
#include "scene/scene_description.h"

namespace lucent {
namespace {

using nlohmann::json;

const json& schemaBakeProperties() {
  static const json schema = json::parse(sceneSchemaText());
  return schema["definitions"]["bake"]["properties"];
}

// A schema value as a flag spells it: 512, auto, 0.001,0.002,0.004.
std::string asFlagText(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (!v.is_array()) return v.dump();
  std::string out;
  for (const json& c : v) out += (out.empty() ? "" : ",") + c.dump();
  return out;
}

bake::Settings fromFlag(const bake::SettingDescription& d, const std::string& text) {
  bake::Settings s;
  bake::setFromText(s, d, text, "--" + std::string(d.flag));
  return s;
}

TEST(BakeSettings, EverySettingOfTheSchemaIsInTheTableAndNoOther) {
  std::set<std::string> table, schema;
  for (const bake::SettingDescription& d : bake::userSettings()) table.insert(std::string(d.name));
  for (const auto& [name, _] : schemaBakeProperties().items()) schema.insert(name);
  EXPECT_EQ(table, schema);
}

TEST(BakeSettings, TheTablesKindsRangesAndDefaultsAreTheSchemas) {
  for (const bake::SettingDescription& d : bake::userSettings()) {
    SCOPED_TRACE(std::string(d.name));
    const json& p = schemaBakeProperties()[std::string(d.name)];
    EXPECT_EQ(p["default"], d.get(bake::Settings{})) << "the schema's default is Settings'";
    switch (d.kind) {
      case bake::SettingKind::Integer:
        EXPECT_EQ(p["type"], "integer");
        EXPECT_EQ(p["minimum"].get<double>(), d.min);
        EXPECT_EQ(p["maximum"].get<double>(), d.max);
        break;
      case bake::SettingKind::Length:
        EXPECT_EQ(p["type"], d.get(bake::Settings{}).is_null() ? json({"number", "null"}) : json("number"))
            << "null where unset is the default";
        EXPECT_EQ(p["exclusiveMinimum"], 0);
        EXPECT_EQ(p["maximum"].get<double>(), d.max);
        break;
      case bake::SettingKind::Lengths:
        EXPECT_EQ(p["type"], "array");
        EXPECT_EQ(p["items"]["type"], "number");
        EXPECT_EQ(p["minItems"], 3);
        EXPECT_EQ(p["maxItems"], 3);
        EXPECT_EQ(p["items"]["exclusiveMinimum"], 0);
        EXPECT_EQ(p["items"]["maximum"].get<double>(), d.max);
        break;
      case bake::SettingKind::Choice: EXPECT_EQ(p["enum"], json(std::vector<std::string>(d.choices.begin(), d.choices.end()))); break;
    }
  }
}

// Each of the schema's examples, given in a scene and given as a flag, is the same setting.
TEST(BakeSettings, ASceneAndAFlagReadAValueAlike) {
  for (const bake::SettingDescription& d : bake::userSettings())
    for (const json& example : schemaBakeProperties()[std::string(d.name)]["examples"]) {
      if (example.is_null()) continue;  // unset: no flag spells it
      SCOPED_TRACE(std::string(d.name) + " = " + example.dump());
      const SceneDescription scene = parseSceneJson(
          {{"model", {{"uri", "m.glb"}}},
           {"materials", {{{"match", "*"}, {"translucency", {{"thickness", {{"bake", {{std::string(d.name), example}}}}}}}}}}});
      const bake::Settings fromScene = std::get<ThicknessBake>(*(*scene.materials[0].translucency)->thickness).settings;
      EXPECT_EQ(fromFlag(d, asFlagText(example)), fromScene);
      EXPECT_EQ(d.get(fromScene), example);
    }
}

// A scene gives lengths in metres, which it divides by model.metresPerUnit; a flag gives them in the
// model's units, as they are.
TEST(BakeSettings, ASceneGivesMetresAndAFlagTheModelsUnits) {
  const SceneDescription scene = parseSceneJson(
      {{"model", {{"uri", "m.glb"}, {"metresPerUnit", 0.01}}},
       {"materials",
        {{{"match", "*"}, {"translucency", {{"thickness", {{"bake", {{"maxDistance", 0.05}, {"meanFreePath", {0.01, 0.02, 0.04}}}}}}}}}}}});
  const bake::Settings fromScene = std::get<ThicknessBake>(*(*scene.materials[0].translucency)->thickness).settings;
  EXPECT_DOUBLE_EQ(*fromScene.maxDistance, 5);
  EXPECT_DOUBLE_EQ(fromScene.meanFreePath.b, 4);
  EXPECT_EQ(fromFlag(*bake::settingFlagged("max-distance"), "5").maxDistance, 5.0);
  // In model units a length may pass the schema's maximum: 1e15 m on a model in nanometres.
  bake::Settings huge = fromScene;
  huge.maxDistance = 1e24;
  EXPECT_EQ(bake::firstProblem(huge), std::nullopt) << "the baker takes any finite length";
}

// The ranges are the schema's for a flag or a query too, and a flag's integer is digits.
TEST(BakeSettings, AFlagIsHeldToTheSchemasRange) {
  const bake::SettingDescription& maxDistance = *bake::settingFlagged("max-distance");
  EXPECT_EQ(fromFlag(maxDistance, "1e15").maxDistance, 1e15);
  EXPECT_EQ(fromFlag(maxDistance, "1e-40").maxDistance, 1e-40) << "above 0, the schema's exclusiveMinimum";
  for (const char* bad : {"1e20", "0", "-1", "nan", "inf", "", "1m", " 1"}) EXPECT_THROW(fromFlag(maxDistance, bad), InputError) << bad;

  const bake::SettingDescription& resolution = *bake::settingFlagged("resolution");
  EXPECT_EQ(fromFlag(resolution, "1024").resolution, 1024);
  for (const char* bad : {"300.5", "15", "8193", "1e9", "x", "1e3", "+512", "0x200", "512.0", " 512", ""})
    EXPECT_THROW(fromFlag(resolution, bad), InputError) << bad;
  EXPECT_EQ(fromFlag(*bake::settingFlagged("seed"), "4294967295").seed, 4294967295u);

  const bake::SettingDescription& meanFreePath = *bake::settingFlagged("mean-free-path");
  EXPECT_EQ(fromFlag(meanFreePath, "0.002").meanFreePath, glm::dvec3(0.002)) << "one number is all three channels";
  EXPECT_EQ(fromFlag(meanFreePath, "1,2,3").meanFreePath, glm::dvec3(1, 2, 3));
  for (const char* bad : {"1,2", "1,2,3,4", "1,,2", "1,2,3,", "0,1,1", "1,2,1e16"})
    EXPECT_THROW(fromFlag(meanFreePath, bad), InputError) << bad;

  EXPECT_EQ(fromFlag(*bake::settingFlagged("law"), "transmittance").law, bake::Law::Transmittance);
  EXPECT_THROW(fromFlag(*bake::settingFlagged("mode"), "Vertex"), InputError) << "choices are spelled as the schema's";
}

TEST(BakeSettings, TheErrorSaysWhatTheSettingTakes) {
  try {
    fromFlag(*bake::settingFlagged("mode"), "both");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems()[0].pointer, "--mode");
    EXPECT_NE(std::string(e.what()).find("expects auto, texture or vertex, got 'both'"), std::string::npos) << e.what();
  }
  EXPECT_EQ(bake::rangeAndDefault(*bake::settingFlagged("samples")), "an integer from 1 to 65536; default 64");
  EXPECT_EQ(bake::rangeAndDefault(*bake::settingFlagged("max-distance")), "a number above 0 and at most 1e+15, in the model's units")
      << "unset by default: its help says what that means";
}

// The baker checks settings built in code against the same table, and names the setting.
TEST(BakeSettings, TheFirstProblemNamesItsSetting) {
  EXPECT_EQ(bake::firstProblem(bake::Settings{}), std::nullopt);
  bake::Settings s;
  s.meanFreePath.g = std::numeric_limits<double>::quiet_NaN();
  const auto problem = bake::firstProblem(s);
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->first->name, "meanFreePath");
  EXPECT_EQ(problem->second, "meanFreePath expects three numbers (R, G, B), each finite and above 0, got 0.001,nan,0.001");
  bake::Settings choice;
  choice.falloff = static_cast<bake::Falloff>(7);
  ASSERT_TRUE(bake::firstProblem(choice));
  EXPECT_EQ(bake::firstProblem(choice)->second, "falloff expects none or linear, got 7") << "an enum past its choices";
  EXPECT_EQ(bake::flagOf("meanFreePath"), "mean-free-path");
  EXPECT_EQ(bake::flagOf("material"), "material") << "not a setting: its own name";
}

}  // namespace
}  // namespace lucent
