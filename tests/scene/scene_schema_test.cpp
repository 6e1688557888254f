// The schema documents itself (every key has a description, examples and, where absence has a
// value, a default), its examples are valid scenes, and its defaults are the parser's.
#include <gtest/gtest.h>

#include "scene/scene_description.h"

namespace lucent {
namespace {

using nlohmann::json;

const json& schema() {
  static const json s = json::parse(sceneSchemaText());
  return s;
}

const json& resolved(const json& node) {
  if (!node.is_object() || !node.contains("$ref")) return node;
  const std::string ref = node["$ref"];  // "#/definitions/NAME"
  return schema().at(json::json_pointer(ref.substr(1)));
}

// A key may go without a default when absence cannot be written as a value: it is required,
// its description says what absence means ("Absent: ..."), or it picks one of the forms of an
// object that has several (the object's "x-expected" lists them).
bool mayLackDefault(const json& object, const std::string& key, const std::string& description) {
  const bool required =
      object.contains("required") && std::find(object["required"].begin(), object["required"].end(), key) != object["required"].end();
  return required || description.find("Absent:") != std::string::npos || object.contains("x-expected");
}

const json& propertiesOf(const json& node) {
  static const json none = json::object();
  return node.is_object() && node.contains("properties") ? node["properties"] : none;
}

// Walks every schema node but the conditions of if/then (which restate keys, not define them)
// and the annotation values themselves. A `then` that narrows a key its object already
// defines (output's bitDepth per format) is a constraint, not a definition: `defined` holds
// the keys of the object whose allOf is being walked.
void collectUndocumented(const json& node, const std::string& pointer, const json& defined, std::vector<std::string>& missing, int& keys) {
  if (node.is_array())
    for (size_t i = 0; i < node.size(); ++i) collectUndocumented(node[i], pointer + "/" + std::to_string(i), defined, missing, keys);
  if (!node.is_object()) return;
  for (const auto& [key, property] : propertiesOf(node).items()) {
    if (property.is_boolean() || defined.contains(key)) continue;  // defined elsewhere
    ++keys;
    const std::string where = pointer + "/properties/" + key;
    // An annotation beside a $ref, else the definition's: a key shared by several objects is
    // documented once, where it is defined.
    auto annotated = [&](const char* name) { return property.contains(name) ? property : resolved(property); };
    const std::string description = annotated("description").value("description", "");
    if (description.empty()) missing.push_back(where + ": description");
    if (!annotated("examples").contains("examples") || annotated("examples")["examples"].empty()) missing.push_back(where + ": examples");
    if (!annotated("default").contains("default") && !mayLackDefault(node, key, description)) missing.push_back(where + ": default");
  }
  for (const auto& [key, child] : node.items()) {
    if (key == "if" || key == "examples" || key == "default") continue;
    const json& inner = key == "allOf" ? propertiesOf(node) : key == "properties" || key == "definitions" ? json::object() : defined;
    collectUndocumented(child, pointer + "/" + key, inner, missing, keys);
  }
}

TEST(SceneSchema, DocumentsEveryKey) {
  std::vector<std::string> missing;
  int keys = 0;
  collectUndocumented(schema(), "", json::object(), missing, keys);
  EXPECT_GE(keys, 78);  // the walk reached the definitions and the lights' branches
  std::string list;
  for (const std::string& m : missing) list += "\n  " + m;
  EXPECT_TRUE(missing.empty()) << missing.size() << " annotations missing:" << list;
}

TEST(SceneSchema, LimitsAreTheRenderers) {
  EXPECT_EQ(schema()["properties"]["lights"]["maxItems"], kMaxLights);
  EXPECT_EQ(schema()["definitions"]["output"]["properties"]["aovs"]["maxItems"], kAovCount);
}

TEST(SceneSchema, ExamplesAreValidScenes) {
  for (const json& example : schema()["examples"]) EXPECT_NO_THROW(parseSceneJson(example)) << example.dump();
  for (const auto& [key, property] : schema()["properties"].items()) {
    if (key == "model") continue;
    for (const json& example : property["examples"]) {
      const json scene = {{"model", {{"uri", "m.glb"}}}, {key, example}};
      EXPECT_NO_THROW(parseSceneJson(scene)) << scene.dump();
    }
  }
}

// The property schemas that apply to `value`: the node's own, and those of each allOf branch
// whose `if` names a constant the value holds (the light types).
std::vector<std::pair<std::string, const json*>> propertiesFor(const json& node, const json& value) {
  std::vector<std::pair<std::string, const json*>> out;
  for (const auto& [key, property] : propertiesOf(node).items()) out.emplace_back(key, &property);
  if (!node.contains("allOf")) return out;
  for (const json& branch : node["allOf"]) {
    if (!branch.contains("then") || !branch["then"].contains("properties")) continue;
    bool applies = branch["if"].contains("properties");
    for (const auto& [key, condition] : propertiesOf(branch["if"]).items())
      applies = applies && condition.contains("const") && value.contains(key) && value[key] == condition["const"];
    if (applies)
      for (const auto& [key, property] : propertiesOf(branch["then"]).items()) out.emplace_back(key, &property);
  }
  return out;
}

// `value` with every absent key that has a schema default written out, recursively. An object
// of several forms (camera, thickness) gets its defaults only `intoForms`: the explicit camera's
// `up` does not belong in a framing camera, nor `texCoord` beside a bake.
json withDefaults(const json& schemaNode, json value, bool intoForms) {
  const json& node = resolved(schemaNode);
  if (value.is_array() && node.contains("items"))
    for (json& item : value) item = withDefaults(node["items"], item, intoForms);
  if (!value.is_object()) return value;
  const bool fill = intoForms || !node.contains("x-expected");
  for (const auto& [key, property] : propertiesFor(node, value)) {
    if (property->is_boolean()) continue;
    if (fill && !value.contains(key) && property->contains("default")) value[key] = (*property)["default"];
    if (value.contains(key)) value[key] = withDefaults(*property, value[key], intoForms);
  }
  return value;
}

TEST(SceneSchema, DefaultsAreTheParsersDefaults) {
  const json scene = json::parse(R"({
    "model": {"uri": "m.glb"},
    "lights": [{"type": "directional", "direction": [0, 0, -1]}, {"type": "point", "position": [0, 1, 0]},
               {"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0]}],
    "materials": [{"match": "*", "translucency": {"thickness": {"bake": {}}}}]})");
  const json explicitScene = withDefaults(schema(), scene, false);
  // The defaults were written out: the frame, the output, each light type's and the bake's.
  EXPECT_EQ(explicitScene["camera"]["frame"]["yfov"], 35);
  EXPECT_EQ(explicitScene["output"]["tonemap"], "khr-pbr-neutral");
  EXPECT_EQ(explicitScene["lights"][0]["intensity"], 3);
  EXPECT_EQ(explicitScene["lights"][2]["outerConeAngle"], 45);
  EXPECT_EQ(explicitScene["materials"][0]["translucency"]["power"], 4);
  EXPECT_EQ(explicitScene["materials"][0]["translucency"]["thickness"]["bake"]["samples"], 64);
  EXPECT_TRUE(parseSceneJson(explicitScene) == parseSceneJson(scene)) << explicitScene.dump(1);
}

TEST(SceneSchema, DefaultsOfTheExplicitCameraAndTheThicknessTextureAreTheParsers) {
  const json scene = json::parse(R"({
    "model": {"uri": "m.glb"}, "camera": {"position": [0, 0, 3], "target": [0, 0, 0]},
    "materials": [{"match": "*", "translucency": {"thickness": {"texture": "t.png"}}}]})");
  const json explicitScene = withDefaults(schema(), scene, true);
  EXPECT_EQ(explicitScene["camera"]["up"], json::parse("[0, 1, 0]"));
  EXPECT_EQ(explicitScene["camera"]["yfov"], 40);
  EXPECT_EQ(explicitScene["materials"][0]["translucency"]["thickness"]["texCoord"], 0);
  EXPECT_TRUE(parseSceneJson(explicitScene) == parseSceneJson(scene)) << explicitScene.dump(1);
}

}  // namespace
}  // namespace lucent
