#include "scene/scene_description.h"

#include <cmath>
#include <regex>
#include <unordered_set>

#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validator.hpp>

#include "core/bounded_json.h"
#include "core/invariant.h"

namespace lucent {
namespace {

using nlohmann::json;

// Scenes are small; anything nested deeper than this is hostile.

std::string escapePointerToken(const std::string& token) {
  std::string out;
  for (char c : token) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

// valijson names a value by a context such as {"<root>", "[lights]", "[0]"}.
std::vector<std::string> tokensFromContext(const std::vector<std::string>& context) {
  std::vector<std::string> tokens;
  for (const std::string& part : context)
    if (part.size() >= 2 && part.front() == '[' && part.back() == ']') tokens.push_back(part.substr(1, part.size() - 2));
  return tokens;
}

std::string pointerFromTokens(const std::vector<std::string>& tokens) {
  std::string pointer;
  for (const std::string& t : tokens) pointer += "/" + escapePointerToken(t);
  return pointer;
}

const json& sceneSchema() {
  static const json schema = json::parse(sceneSchemaText());
  return schema;
}

}  // namespace

const json& translucencyPresets() {
  static const json& presets = sceneSchema().at(json::json_pointer("/definitions/translucency/properties/preset/x-presets"));
  return presets;
}

json mergeTranslucency(json base, const json& over) {
  for (const auto& [key, value] : over.items()) {
    const bool bothBake = key == "thickness" && value.contains("bake") && base.contains("thickness") && base["thickness"].contains("bake");
    if (bothBake)
      base["thickness"]["bake"].merge_patch(value["bake"]);
    else
      base[key] = value;
  }
  return base;
}

json withPreset(const json& translucency) {
  if (!translucency.is_object() || !translucency.contains("preset")) return translucency;
  json own = translucency;
  own.erase("preset");
  return mergeTranslucency(translucencyPresets().at(translucency["preset"].get<std::string>()), own);
}

namespace {

const json& resolveRef(const json& node) {
  const json* n = &node;
  while (n->is_object() && n->contains("$ref")) {
    std::string ref = (*n)["$ref"];  // "#/definitions/NAME"
    n = &sceneSchema().at(json::json_pointer(ref.substr(1)));
  }
  return *n;
}

// Which subschemas schemaNodesAt follows: every `then` too (to quote what a field allows), or
// only what applies whatever the instance holds.
enum class SchemaBranches { All, Unconditional };

// Every schema node that applies to the instance value at `tokens`: following $ref,
// allOf (and its `then`s unless Unconditional), properties and items.
void schemaNodesAt(const json& node, const std::vector<std::string>& tokens, size_t depth, std::vector<const json*>& out,
                   SchemaBranches branches = SchemaBranches::All) {
  const json& n = resolveRef(node);
  if (!n.is_object()) return;
  if (n.contains("allOf"))
    for (const json& sub : n["allOf"]) {
      schemaNodesAt(sub, tokens, depth, out, branches);
      if (branches == SchemaBranches::All && sub.contains("then")) schemaNodesAt(sub["then"], tokens, depth, out, branches);
    }
  if (depth == tokens.size()) {
    out.push_back(&n);
    return;
  }
  const std::string& token = tokens[depth];
  if (n.contains("properties") && n["properties"].contains(token)) schemaNodesAt(n["properties"][token], tokens, depth + 1, out, branches);
  if (n.contains("items") && !token.empty() && std::isdigit(static_cast<unsigned char>(token[0])))
    schemaNodesAt(n["items"], tokens, depth + 1, out, branches);
}

std::string allowedValues(const std::vector<std::string>& tokens) {
  std::vector<const json*> nodes;
  schemaNodesAt(sceneSchema(), tokens, 0, nodes);
  std::string allowed;
  for (const json* n : nodes)
    if (n->contains("enum")) allowed = (*n)["enum"].dump();
  return allowed;
}

// The forms a value may take, for an error message: the schema's "x-expected" annotation (its
// "description" is prose for editors and /v1/schema, too long to quote in every error).
std::string describedAs(const std::vector<std::string>& tokens) {
  std::vector<const json*> nodes;
  schemaNodesAt(sceneSchema(), tokens, 0, nodes);
  for (const json* n : nodes)
    if (n->contains("x-expected")) return (*n)["x-expected"];
  return {};
}

// What the schema says of a broken constraint in its own words: the "x-message" annotation
// beside the `keyword` it explains (valijson's "Array should contain no more than 0 elements"
// says what, not why). Only a node holding that keyword counts: the message of a format's
// branch that forbids AOVs must not answer a repeated AOV.
std::string schemaMessage(const std::vector<std::string>& tokens, const char* keyword) {
  std::vector<const json*> nodes;
  schemaNodesAt(sceneSchema(), tokens, 0, nodes);
  for (const json* n : nodes)
    if (n->contains("x-message") && n->contains(keyword)) return (*n)["x-message"];
  return {};
}

// Turns a valijson error into a user-facing problem, or nothing when the error only
// summarises errors reported deeper down ("Failed to validate item #0 in array").
std::optional<Problem> problemFromValidationError(const valijson::ValidationResults::Error& error) {
  static const std::regex summaries(
      "^(Failed to validate against schema associated with property name|Failed to validate item #|"
      "Failed to validate against a conditional schema|Failed to validate against child schema)");
  if (std::regex_search(error.description, summaries)) return std::nullopt;

  std::vector<std::string> tokens = tokensFromContext(error.context);
  std::string message = error.description;
  static const std::regex unknownKey("could not be validated using 'properties' or 'additionalProperties' constraints: '(.*)'\\.$");
  std::smatch m;
  if (std::regex_search(message, m, unknownKey)) {
    tokens.push_back(m[1]);
    message = "unknown key '" + m[1].str() + "'";
    std::string context = describedAs({tokens.begin(), tokens.end() - 1});
    if (!context.empty()) message += " (expected " + context + ")";
  } else if (const std::string own = message.rfind("Array should contain no more than", 0) == 0 ? schemaMessage(tokens, "maxItems") : "";
             !own.empty()) {
    message = own;
  } else if (message.find("enum") != std::string::npos) {
    message = "not an allowed value; allowed: " + allowedValues(tokens);
  } else if (message.find("'type' constraint") != std::string::npos || message.find("Object should have") != std::string::npos) {
    std::string expected = describedAs(tokens);
    if (!expected.empty()) message += " Expected " + expected + ".";
  }
  // std::to_string prints 0.000000: trim the zeros.
  static const std::regex zeroFraction("(\\d)\\.0+\\b"), trailingZeros("(\\.\\d*?)0+\\b");
  message = std::regex_replace(message, zeroFraction, "$1");
  message = std::regex_replace(message, trailingZeros, "$1");
  return Problem{pointerFromTokens(tokens), message};
}

void collectNonFinite(const json& value, const std::string& pointer, std::vector<Problem>& problems) {
  if (value.is_number_float() && !std::isfinite(value.get<double>()))
    problems.push_back({pointer, "number is not finite (NaN or Infinity are not allowed)"});
  else if (value.is_object())
    for (const auto& [key, child] : value.items()) collectNonFinite(child, pointer + "/" + escapePointerToken(key), problems);
  else if (value.is_array())
    for (size_t i = 0; i < value.size(); ++i) collectNonFinite(value[i], pointer + "/" + std::to_string(i), problems);
}

// Arrays longer than their schema's maxItems, found in one walk before the validator runs:
// valijson checks every item of an array (and uniqueItems compares every pair) even when the
// array is too long to accept, so a 10 KB scene of 1,000 AOVs took a minute to refuse. Only
// unconditional schemas count (a `then` may forbid AOVs for a format the scene does not use).
void collectOversizedArrays(const json& value, std::vector<std::string>& tokens, std::vector<Problem>& problems) {
  if (value.is_array()) {
    std::vector<const json*> nodes;
    schemaNodesAt(sceneSchema(), tokens, 0, nodes, SchemaBranches::Unconditional);
    for (const json* n : nodes)
      if (n->contains("maxItems") && value.size() > (*n)["maxItems"].get<size_t>()) {
        problems.push_back({pointerFromTokens(tokens),
                            "has " + std::to_string(value.size()) + " items; at most " + (*n)["maxItems"].dump() + " are allowed"});
        return;
      }
  }
  if (!value.is_array() && !value.is_object()) return;
  size_t index = 0;
  for (const auto& [key, child] : value.items()) {
    tokens.push_back(value.is_array() ? std::to_string(index++) : key);
    collectOversizedArrays(child, tokens, problems);
    tokens.pop_back();
  }
}

// At most this many problems are listed; a scene with more has one cause to fix first.
constexpr size_t kMaxProblems = 100;

std::vector<Problem> validateAgainstSchema(const json& scene) {
  static const std::unique_ptr<valijson::Schema> schema = [] {
    auto s = std::make_unique<valijson::Schema>();
    valijson::SchemaParser parser;
    valijson::adapters::NlohmannJsonAdapter adapter(sceneSchema());
    parser.populateSchema(adapter, *s);
    return s;
  }();
  valijson::Validator validator;
  valijson::ValidationResults results;
  valijson::adapters::NlohmannJsonAdapter target(scene);
  std::vector<Problem> problems;
  std::vector<std::string> tokens;
  collectOversizedArrays(scene, tokens, problems);
  if (!problems.empty()) return problems;
  collectNonFinite(scene, "", problems);
  if (validator.validate(*schema, target, &results)) return problems;
  std::unordered_set<std::string> reported;
  for (const Problem& p : problems) reported.insert(p.pointer);
  valijson::ValidationResults::Error error;
  while (problems.size() < kMaxProblems && results.popError(error)) {
    std::optional<Problem> p = problemFromValidationError(error);
    if (p && reported.insert(p->pointer).second) problems.push_back(std::move(*p));
  }
  return problems;
}

// ---- reading the validated JSON into SceneDescription ----

glm::dvec3 vec3(const json& v) { return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()}; }
glm::dvec4 vec4(const json& v) { return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>(), v[3].get<double>()}; }

template <typename T>
void read(const json& object, const char* key, T& into) {
  if (object.contains(key)) into = object[key].get<T>();
}
void readVec3(const json& object, const char* key, glm::dvec3& into) {
  if (object.contains(key)) into = vec3(object[key]);
}

Projection projectionOf(const json& object) {
  return object.value("projection", "perspective") == "orthographic" ? Projection::Orthographic : Projection::Perspective;
}

CameraDescription readCamera(const json& c) {
  if (c.contains("frame")) {
    FramingCamera f;
    const json& fr = c["frame"];
    read(fr, "azimuth", f.azimuth);
    read(fr, "elevation", f.elevation);
    read(fr, "yfov", f.yfov);
    read(fr, "padding", f.padding);
    read(fr, "turntable", f.turntable);
    f.projection = projectionOf(fr);
    return f;
  }
  if (c.contains("gltfCamera")) return GltfCameraRef{c["gltfCamera"].get<int>()};
  ExplicitCamera e;
  e.position = vec3(c["position"]);
  e.target = vec3(c["target"]);
  readVec3(c, "up", e.up);
  e.projection = projectionOf(c);
  read(c, "yfov", e.yfov);
  read(c, "ymag", e.ymag);
  if (c.contains("near")) e.near = c["near"].get<double>();
  if (c.contains("far")) e.far = c["far"].get<double>();
  return e;
}

LightDescription readLight(const json& l) {
  LightDescription light;
  const std::string type = l["type"];
  light.type = type == "directional" ? LightType::Directional : type == "spot" ? LightType::Spot : LightType::Point;
  light.intensity = light.type == LightType::Directional ? 3 : 10;
  readVec3(l, "position", light.position);
  readVec3(l, "direction", light.direction);
  readVec3(l, "color", light.color);
  read(l, "intensity", light.intensity);
  read(l, "range", light.range);
  read(l, "innerConeAngle", light.innerConeAngle);
  read(l, "outerConeAngle", light.outerConeAngle);
  read(l, "translucencyScale", light.translucencyScale);
  read(l, "castShadows", light.castShadows);
  return light;
}

// Each setting the object gives, by the one table of them (bake_settings.h); the schema has
// checked their values.
bake::Settings readBake(const json& b) {
  bake::Settings s;
  for (const bake::SettingDescription& d : bake::userSettings())
    if (b.contains(d.name)) d.set(s, b[d.name]);
  return s;
}

ThicknessSource readThickness(const json& t) {
  if (t.contains("texture")) return ThicknessTexture{t["texture"], t.value("texCoord", 0)};
  if (t.contains("value")) {
    const json& v = t["value"];
    return ThicknessValue{v.is_number() ? glm::dvec3(v.get<double>()) : vec3(v)};
  }
  return ThicknessBake{readBake(t["bake"])};
}

Translucency readTranslucency(const json& given) {
  const json t = withPreset(given);
  Translucency tr;
  read(t, "power", tr.power);
  read(t, "distortion", tr.distortion);
  read(t, "ambient", tr.ambient);
  read(t, "scale", tr.scale);
  readVec3(t, "tint", tr.tint);
  readVec3(t, "wrap", tr.wrap);
  read(t, "diffuseScale", tr.diffuseScale);
  if (t.contains("thickness")) tr.thickness = readThickness(t["thickness"]);
  return tr;
}

std::optional<SceneTexture> readTextureOverride(const json& t) {
  if (t.is_null()) return std::nullopt;
  SceneTexture texture{t["uri"], std::nullopt};
  if (t.contains("texCoord")) texture.texCoord = t["texCoord"].get<int>();
  return texture;
}

MaterialOverride readMaterialOverride(const json& m, size_t index) {
  MaterialOverride o;
  o.pointer = "/materials/" + std::to_string(index);
  const json& match = m["match"];
  if (match.is_object() && match.contains("name"))
    o.match = {MaterialMatch::Kind::Name, match["name"], 0};
  else if (match.is_object())
    o.match = {MaterialMatch::Kind::Index, {}, match["index"].get<int>()};
  if (m.contains("baseColorFactor")) o.baseColorFactor = vec4(m["baseColorFactor"]);
  if (m.contains("metallicFactor")) o.metallicFactor = m["metallicFactor"].get<double>();
  if (m.contains("roughnessFactor")) o.roughnessFactor = m["roughnessFactor"].get<double>();
  if (m.contains("emissiveFactor")) o.emissiveFactor = vec3(m["emissiveFactor"]);
  if (m.contains("ior")) o.ior = m["ior"].get<double>();
  if (m.contains("specularFactor")) o.specularFactor = m["specularFactor"].get<double>();
  if (m.contains("specularColorFactor")) o.specularColorFactor = vec3(m["specularColorFactor"]);
  if (m.contains("clearcoatFactor")) o.clearcoatFactor = m["clearcoatFactor"].get<double>();
  if (m.contains("clearcoatRoughnessFactor")) o.clearcoatRoughnessFactor = m["clearcoatRoughnessFactor"].get<double>();
  if (m.contains("sheenColorFactor")) o.sheenColorFactor = vec3(m["sheenColorFactor"]);
  if (m.contains("sheenRoughnessFactor")) o.sheenRoughnessFactor = m["sheenRoughnessFactor"].get<double>();
  if (m.contains("iridescenceFactor")) o.iridescenceFactor = m["iridescenceFactor"].get<double>();
  if (m.contains("iridescenceIor")) o.iridescenceIor = m["iridescenceIor"].get<double>();
  if (m.contains("iridescenceThicknessMinimum")) o.iridescenceThicknessMinimum = m["iridescenceThicknessMinimum"].get<double>();
  if (m.contains("iridescenceThicknessMaximum")) o.iridescenceThicknessMaximum = m["iridescenceThicknessMaximum"].get<double>();
  if (m.contains("anisotropyStrength")) o.anisotropyStrength = m["anisotropyStrength"].get<double>();
  if (m.contains("anisotropyRotation")) o.anisotropyRotation = m["anisotropyRotation"].get<double>();
  for (size_t s = 0; s < kTextureSlotCount; ++s)
    if (const char* key = textureSlotName(TextureSlot(s)); m.contains(key)) o.textures[s] = readTextureOverride(m[key]);
  if (m.contains("translucency"))
    o.translucency = m["translucency"].is_null() ? std::optional<Translucency>() : readTranslucency(m["translucency"]);
  return o;
}

Aov aovFromName(const std::string& name) {
  int i = 0;
  while (i < kAovCount && name != aovName(static_cast<Aov>(i))) ++i;
  LUCENT_CHECK(i < kAovCount, "the schema admitted an unknown AOV '" + name + "'");
  return static_cast<Aov>(i);
}

OutputDescription readOutput(const json& o) {
  OutputDescription out;
  read(o, "width", out.width);
  read(o, "height", out.height);
  if (o.contains("format")) out.format = formatFromName(o["format"]);
  if (o.contains("bitDepth")) out.bitDepth = o["bitDepth"].get<int>();
  read(o, "quality", out.quality);
  if (o.contains("background")) {
    out.background = vec4(o["background"]);
    out.backgroundWritten.value = true;
  }
  read(o, "exposure", out.exposure);
  const std::string tonemap = o.value("tonemap", "khr-pbr-neutral");
  out.tonemap = tonemap == "aces" ? Tonemap::Aces : tonemap == "none" ? Tonemap::None : Tonemap::KhrPbrNeutral;
  const std::string aa = o.value("antialias", "fxaa");
  out.antialias = aa == "none" ? Antialias::None : aa == "ssaa4" ? Antialias::Ssaa4 : Antialias::Fxaa;
  if (o.contains("aovs"))
    for (const json& a : o["aovs"]) out.aovs.push_back(aovFromName(a));
  if (o.contains("layer") && o["layer"] != "beauty") out.layer = aovFromName(o["layer"]);
  return out;
}

ShadowSettings readShadows(const json& s) {
  ShadowSettings shadows;
  read(s, "enabled", shadows.enabled);
  read(s, "resolution", shadows.resolution);
  if (s.value("filter", "pcf") == "bilinear") shadows.filter = ShadowFilter::Bilinear;
  return shadows;
}

std::optional<EnvironmentDescription> readEnvironment(const json& e) {
  if (e.is_null()) return std::nullopt;
  EnvironmentDescription env;
  if (e.contains("uri")) env.uri = e["uri"].get<std::string>();
  read(e, "intensity", env.intensity);
  read(e, "rotation", env.rotation);
  return env;
}

// The scene states the medium's lengths in metres (schema: model.metresPerUnit); the baker
// measures in the model's units.
void inModelUnits(MaterialOverride& m, double metresPerUnit) {
  if (!m.translucency || !*m.translucency || !(*m.translucency)->thickness) return;  // absent, null, or no thickness given
  auto* bake = std::get_if<ThicknessBake>(&*(*m.translucency)->thickness);
  if (!bake) return;
  bake::lengthsInModelUnits(bake->settings, metresPerUnit);
}

SceneDescription readScene(const json& s) {
  SceneDescription scene;
  if (s["model"].contains("id"))
    scene.modelId = s["model"]["id"].get<std::string>();
  else
    scene.modelUri = s["model"]["uri"];
  if (s.contains("camera")) scene.camera = readCamera(s["camera"]);
  if (s.contains("lights")) {
    scene.lights.emplace();
    for (const json& l : s["lights"]) scene.lights->push_back(readLight(l));
  }
  if (s.contains("ambient")) {
    readVec3(s["ambient"], "color", scene.ambientColor);
    read(s["ambient"], "intensity", scene.ambientIntensity);
  }
  if (s.contains("environment")) scene.environment = readEnvironment(s["environment"]);
  if (s.contains("materials"))
    for (size_t i = 0; i < s["materials"].size(); ++i) scene.materials.push_back(readMaterialOverride(s["materials"][i], i));
  if (s.contains("shadows")) scene.shadows = readShadows(s["shadows"]);
  if (s.contains("output")) scene.output = readOutput(s["output"]);
  read(s["model"], "metresPerUnit", scene.metresPerUnit);
  if (s["model"].contains("variant")) scene.variant = s["model"]["variant"].get<std::string>();
  if (s["model"].contains("animation")) {
    const json& a = s["model"]["animation"];
    AnimationTime& t = scene.animation.emplace();
    if (a.contains("clip") && a["clip"].is_string()) t.clip = a["clip"].get<std::string>();
    if (a.contains("clip") && a["clip"].is_number()) t.clip = a["clip"].get<int>();
    read(a, "time", t.time);
  }
  for (MaterialOverride& m : scene.materials) inModelUnits(m, scene.metresPerUnit);
  return scene;
}

// Rules the schema cannot state.
std::vector<Problem> semanticProblems(const SceneDescription& scene) {
  std::vector<Problem> problems;
  if (const auto* e = std::get_if<ExplicitCamera>(&scene.camera)) {
    glm::dvec3 view = e->target - e->position;
    double len = glm::length(view);
    if (len <= 1e-12 * std::max(1.0, glm::length(e->position)))
      problems.push_back({"/camera/target", "camera position equals its target: the view direction is undefined"});
    else if (glm::length(glm::cross(view / len, e->up)) <= 1e-9 * glm::length(e->up))
      problems.push_back({"/camera/up", "up is parallel to the view direction (or zero): the camera roll is undefined"});
    if (e->near && e->far && *e->near >= *e->far) problems.push_back({"/camera/far", "far must be greater than near"});
  }
  if (scene.lights)
    for (size_t i = 0; i < scene.lights->size(); ++i) {
      const LightDescription& l = (*scene.lights)[i];
      const std::string at = "/lights/" + std::to_string(i);
      if (l.type != LightType::Point && glm::length(l.direction) == 0.0)
        problems.push_back({at + "/direction", "direction must not be the zero vector"});
      if (l.type == LightType::Spot && l.innerConeAngle >= l.outerConeAngle)
        problems.push_back({at + "/innerConeAngle", "innerConeAngle must be less than outerConeAngle (0 <= inner < outer <= 90)"});
    }
  return problems;
}

}  // namespace

const char* textureSlotName(TextureSlot slot) {
  static constexpr const char* kNames[kTextureSlotCount] = {"baseColorTexture", "metallicRoughnessTexture", "normalTexture",
                                                            "occlusionTexture", "emissiveTexture"};
  return kNames[static_cast<size_t>(slot)];
}

TextureRef Material::*textureSlotOf(TextureSlot slot) {
  static constexpr TextureRef Material::*kMembers[kTextureSlotCount] = {&Material::baseColor, &Material::metallicRoughness,
                                                                        &Material::normal, &Material::occlusion, &Material::emissive};
  return kMembers[static_cast<size_t>(slot)];
}

int OutputDescription::resolvedBitDepth() const {
  if (bitDepth) return *bitDepth;
  return resolvedFormat() == ImageFormat::Exr ? 32 : 8;
}

// The size rules, and, once the format is known, the rules that depend on it.
static std::vector<Problem> outputProblems(const OutputDescription& o) {
  std::vector<Problem> problems;
  const int64_t pixels = static_cast<int64_t>(o.width) * o.height;
  if (pixels > kMaxOutputPixels)
    problems.push_back({"/output", "width x height is " + std::to_string(pixels) + " pixels; at most " + std::to_string(kMaxOutputPixels) +
                                       " are allowed"});
  if (o.antialias == Antialias::Ssaa4 && pixels > 4194304)
    problems.push_back({"/output/antialias", "ssaa4 renders 4 samples a pixel: at most 4194304 output pixels (2048x2048)"});
  if (!o.format) return problems;
  const ImageFormat f = o.resolvedFormat();
  const int depth = o.resolvedBitDepth();
  const bool depthOk = f == ImageFormat::Exr   ? (depth == 16 || depth == 32)
                       : f == ImageFormat::Png ? (depth == 8 || depth == 16)
                                               : depth == 8;
  if (!depthOk)
    problems.push_back({"/output/bitDepth", "bitDepth " + std::to_string(depth) + " is not available for " + formatName(f) +
                                                " (png: 8 or 16; exr: 16 or 32; jpeg, webp: 8)"});
  if (!o.aovs.empty() && f != ImageFormat::Exr)
    problems.push_back({"/output/aovs", std::string("AOVs need the exr format; the output is ") + formatName(f)});
  return problems;
}

void checkOutput(const OutputDescription& o) {
  const std::vector<Problem> problems = outputProblems(o);
  if (!problems.empty()) throw InputError(problems);
}

SceneDescription parseSceneJson(const nlohmann::json& scene) {
  std::vector<Problem> problems = validateAgainstSchema(scene);
  if (!problems.empty()) throw InputError(problems);
  SceneDescription description = readScene(scene);
  problems = semanticProblems(description);
  for (Problem& p : outputProblems(description.output)) problems.push_back(std::move(p));
  if (!problems.empty()) throw InputError(problems);
  return description;
}

SceneDescription parseScene(const std::string& jsonText, int maxDepth) { return parseSceneJson(parseBoundedJson(jsonText, maxDepth, "")); }

SceneDescription thumbnailScene(std::string modelUri, int width, int height) {
  return parseSceneJson(json{{"model", {{"uri", std::move(modelUri)}}}, {"output", {{"width", width}, {"height", height}}}});
}

}  // namespace lucent
