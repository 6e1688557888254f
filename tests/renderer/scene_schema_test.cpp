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
  const bool required = object.contains("required") && std::find(object["required"].begin(), object["required"].end(), key) !=
                                                           object["required"].end();
  return required || description.find("Absent:") != std::string::npos || object.contains("x-expected");
}

// Walks every schema node but the conditions of if/then (which restate keys, not define them)
// and the annotation values themselves.
void collectUndocumented(const json& node, const std::string& pointer, std::vector<std::string>& missing, int& keys) {
  if (node.is_array())
    for (size_t i = 0; i < node.size(); ++i) collectUndocumented(node[i], pointer + "/" + std::to_string(i), missing, keys);
  if (!node.is_object()) return;
  if (node.contains("properties"))
    for (const auto& [key, property] : node["properties"].items()) {
      if (property.is_boolean()) continue;  // `"type": true` in a then: defined elsewhere
      ++keys;
      const std::string where = pointer + "/properties/" + key;
      const std::string description = property.value("description", "");
      if (description.empty()) missing.push_back(where + ": description");
      if (!property.contains("examples") || property["examples"].empty()) missing.push_back(where + ": examples");
      if (!property.contains("default") && !mayLackDefault(node, key, description)) missing.push_back(where + ": default");
    }
  for (const auto& [key, child] : node.items())
    if (key != "if" && key != "examples" && key != "default") collectUndocumented(child, pointer + "/" + key, missing, keys);
}

TEST(SceneSchema, DocumentsEveryKey) {
  std::vector<std::string> missing;
  int keys = 0;
  collectUndocumented(schema(), "", missing, keys);
  EXPECT_GT(keys, 80);  // the walk reached the definitions and the lights' branches
  std::string list;
  for (const std::string& m : missing) list += "\n  " + m;
  EXPECT_TRUE(missing.empty()) << missing.size() << " annotations missing:" << list;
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
  for (const auto& [key, property] : node.value("properties", json::object()).items()) out.emplace_back(key, &node["properties"][key]);
  for (const json& branch : node.value("allOf", json::array())) {
    if (!branch.contains("then") || !branch["then"].contains("properties")) continue;
    bool applies = branch["if"].contains("properties");
    for (const auto& [key, condition] : branch["if"].value("properties", json::object()).items())
      applies = applies && condition.contains("const") && value.contains(key) && value[key] == condition["const"];
    if (applies)
      for (const auto& [key, property] : branch["then"]["properties"].items()) out.emplace_back(key, &branch["then"]["properties"][key]);
  }
  return out;
}

// `value` with every absent key that has a schema default written out, recursively.
json withDefaults(const json& schemaNode, json value) {
  const json& node = resolved(schemaNode);
  if (value.is_array() && node.contains("items"))
    for (json& item : value) item = withDefaults(node["items"], item);
  if (!value.is_object()) return value;
  for (const auto& [key, property] : propertiesFor(node, value)) {
    if (property->is_boolean()) continue;
    if (!value.contains(key) && property->contains("default")) value[key] = (*property)["default"];
    if (value.contains(key)) value[key] = withDefaults(*property, value[key]);
  }
  return value;
}

TEST(SceneSchema, DefaultsAreTheParsersDefaults) {
  const json scene = json::parse(R"({
    "model": {"uri": "m.glb"},
    "lights": [{"type": "directional", "direction": [0, 0, -1]}, {"type": "point", "position": [0, 1, 0]},
               {"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0]}],
    "materials": [{"match": "*", "translucency": {"thickness": {"bake": {}}}},
                  {"match": {"index": 0}, "translucency": {"thickness": {"texture": "t.png"}}}]})");
  const json explicitScene = withDefaults(schema(), scene);
  // The defaults were written out: the frame, the output, each light type's and the bake's.
  EXPECT_EQ(explicitScene["camera"]["frame"]["yfov"], 35);
  EXPECT_EQ(explicitScene["output"]["tonemap"], "khr-pbr-neutral");
  EXPECT_EQ(explicitScene["lights"][0]["intensity"], 3);
  EXPECT_EQ(explicitScene["lights"][2]["outerConeAngle"], 45);
  EXPECT_EQ(explicitScene["materials"][0]["translucency"]["thickness"]["bake"]["samples"], 64);
  EXPECT_TRUE(parseSceneJson(explicitScene) == parseSceneJson(scene)) << explicitScene.dump(1);
}

}  // namespace
}  // namespace lucent
