// Each rule of scene.md broken once: an InputError with the JSON pointer at fault.
#include <chrono>

#include <gtest/gtest.h>

#include "model/procedural_mesh.h"
#include "scene/resolved_scene.h"
#include "scene/scene_description.h"

namespace lucent {
namespace {

std::vector<Problem> problemsOf(const std::string& json) {
  try {
    parseScene(json);
  } catch (const InputError& e) {
    return e.problems();
  }
  return {};
}

bool hasPointer(const std::vector<Problem>& ps, const std::string& pointer) {
  for (const Problem& p : ps)
    if (p.pointer == pointer) return true;
  return false;
}

struct BadScene {
  std::string name, json, pointer;
};

class BadScenes : public ::testing::TestWithParam<BadScene> {};

TEST_P(BadScenes, NamesThePointer) {
  const auto problems = problemsOf(GetParam().json);
  ASSERT_FALSE(problems.empty()) << GetParam().json;
  EXPECT_TRUE(hasPointer(problems, GetParam().pointer)) << describe(problems);
}

INSTANTIATE_TEST_SUITE_P(
    SceneMd, BadScenes,
    ::testing::Values(
        BadScene{"MalformedJson", R"({"model": )", "/model"},
        BadScene{"NaNLiteral", R"({"model": {"uri": "a.glb"}, "ambient": {"intensity": NaN}})", "/ambient/intensity"},
        BadScene{"Infinity", R"({"model": {"uri": "a.glb"}, "ambient": {"intensity": 1e999}})", "/ambient/intensity"},
        BadScene{"InfinityInALight", R"({"model": {"uri": "a.glb"}, "lights": [{"type": "point"}, {"intensity": 1e999}]})",
                 "/lights/1/intensity"},
        BadScene{"MalformedInAnArray", R"({"model": {"uri": "a.glb"}, "lights": [{"type": "point"}, {"type": }]})", "/lights/1/type"},
        BadScene{"MissingModel", R"({})", ""}, BadScene{"WrongVersion", R"({"version": 2, "model": {"uri": "a.glb"}})", "/version"},
        BadScene{"ZeroMetresPerUnit", R"({"model": {"uri": "a.glb", "metresPerUnit": 0}})", "/model/metresPerUnit"},
        BadScene{"UnknownTopLevelKey", R"({"model": {"uri": "a.glb"}, "lighs": []})", "/lighs"},
        BadScene{"TypoInLight", R"({"model": {"uri": "a.glb"}, "lights": [{"type": "point", "position": [0,0,0], "intensty": 3}]})",
                 "/lights/0/intensty"},
        BadScene{"NegativeIntensity", R"({"model": {"uri": "a.glb"}, "lights": [{"type": "point", "position": [0,0,0], "intensity": -1}]})",
                 "/lights/0/intensity"},
        BadScene{"TooManyLights",
                 R"({"model": {"uri": "a.glb"}, "lights": [)" +
                     [] {
                       std::string l;
                       for (int i = 0; i < 65; ++i) l += std::string(i ? "," : "") + R"({"type": "directional", "direction": [0,0,1]})";
                       return l;
                     }() +
                     "]}",
                 "/lights"},
        BadScene{"UnknownLightType", R"({"model": {"uri": "a.glb"}, "lights": [{"type": "area"}]})", "/lights/0/type"},
        BadScene{
            "SpotInnerNotBelowOuter",
            R"({"model": {"uri": "a.glb"}, "lights": [{"type": "spot", "position": [0,0,0], "direction": [0,0,1], "innerConeAngle": 40, "outerConeAngle": 30}]})",
            "/lights/0/innerConeAngle"},
        BadScene{
            "SpotOuterAbove90",
            R"({"model": {"uri": "a.glb"}, "lights": [{"type": "spot", "position": [0,0,0], "direction": [0,0,1], "outerConeAngle": 95}]})",
            "/lights/0/outerConeAngle"},
        BadScene{"ZeroDirection", R"({"model": {"uri": "a.glb"}, "lights": [{"type": "directional", "direction": [0,0,0]}]})",
                 "/lights/0/direction"},
        BadScene{"NegativeTranslucencyScale",
                 R"({"model": {"uri": "a.glb"}, "lights": [{"type": "directional", "direction": [0,0,1], "translucencyScale": -1}]})",
                 "/lights/0/translucencyScale"},
        BadScene{"CameraPositionEqualsTarget", R"({"model": {"uri": "a.glb"}, "camera": {"position": [1,2,3], "target": [1,2,3]}})",
                 "/camera/target"},
        BadScene{"CameraUpParallel", R"({"model": {"uri": "a.glb"}, "camera": {"position": [0,5,0], "target": [0,0,0]}})", "/camera/up"},
        BadScene{"CameraTwoForms", R"({"model": {"uri": "a.glb"}, "camera": {"frame": {}, "gltfCamera": 0}})", "/camera"},
        BadScene{"CameraMissingTarget", R"({"model": {"uri": "a.glb"}, "camera": {"position": [0,0,1]}})", "/camera"},
        BadScene{"ElevationOutOfRange", R"({"model": {"uri": "a.glb"}, "camera": {"frame": {"elevation": 100}}})",
                 "/camera/frame/elevation"},
        BadScene{"BadProjection", R"({"model": {"uri": "a.glb"}, "camera": {"frame": {"projection": "fisheye"}}})",
                 "/camera/frame/projection"},
        BadScene{"BadMatch", R"({"model": {"uri": "a.glb"}, "materials": [{"match": "Skin"}]})", "/materials/0/match"},
        BadScene{"NegativePower", R"({"model": {"uri": "a.glb"}, "materials": [{"match": "*", "translucency": {"power": -1}}]})",
                 "/materials/0/translucency/power"},
        BadScene{"NegativeTint", R"({"model": {"uri": "a.glb"}, "materials": [{"match": "*", "translucency": {"tint": [1, -1, 1]}}]})",
                 "/materials/0/translucency/tint/1"},
        BadScene{"WrapAboveOne", R"({"model": {"uri": "a.glb"}, "materials": [{"match": "*", "translucency": {"wrap": [0.1, 1.5, 0]}}]})",
                 "/materials/0/translucency/wrap/1"},
        BadScene{"ThicknessValueAboveOne",
                 R"({"model": {"uri": "a.glb"}, "materials": [{"match": "*", "translucency": {"thickness": {"value": 2}}}]})",
                 "/materials/0/translucency/thickness/value"},
        BadScene{"ThicknessTwoSources",
                 R"({"model": {"uri": "a.glb"}, "materials": [{"match": "*", "translucency": {"thickness": {"value": 1, "bake": {}}}}]})",
                 "/materials/0/translucency/thickness"},
        BadScene{
            "BakeResolution",
            R"({"model": {"uri": "a.glb"}, "materials": [{"match": "*", "translucency": {"thickness": {"bake": {"resolution": 8}}}}]})",
            "/materials/0/translucency/thickness/bake/resolution"},
        BadScene{"BakeSamples",
                 R"({"model": {"uri": "a.glb"}, "materials": [{"match": "*", "translucency": {"thickness": {"bake": {"samples": 0}}}}]})",
                 "/materials/0/translucency/thickness/bake/samples"},
        BadScene{"MetallicAboveOne", R"({"model": {"uri": "a.glb"}, "materials": [{"match": "*", "metallicFactor": 1.5}]})",
                 "/materials/0/metallicFactor"},
        BadScene{"WidthZero", R"({"model": {"uri": "a.glb"}, "output": {"width": 0}})", "/output/width"},
        BadScene{"TooManyPixels", R"({"model": {"uri": "a.glb"}, "output": {"width": 8192, "height": 4096}})", "/output"},
        BadScene{"UnknownFormat", R"({"model": {"uri": "a.glb"}, "output": {"format": "gif"}})", "/output/format"},
        BadScene{"PngBitDepth32", R"({"model": {"uri": "a.glb"}, "output": {"format": "png", "bitDepth": 32}})", "/output/bitDepth"},
        BadScene{"ExrBitDepth8", R"({"model": {"uri": "a.glb"}, "output": {"format": "exr", "bitDepth": 8}})", "/output/bitDepth"},
        BadScene{"QualityZero", R"({"model": {"uri": "a.glb"}, "output": {"format": "jpeg", "quality": 0}})", "/output/quality"},
        BadScene{"AovsWithPng", R"({"model": {"uri": "a.glb"}, "output": {"format": "png", "aovs": ["albedo"]}})", "/output/aovs"},
        BadScene{"UnknownAov", R"({"model": {"uri": "a.glb"}, "output": {"format": "exr", "aovs": ["beauty"]}})", "/output/aovs/0"},
        BadScene{"UnknownTonemap", R"({"model": {"uri": "a.glb"}, "output": {"tonemap": "filmic"}})", "/output/tonemap"},
        BadScene{"NegativeBackground", R"({"model": {"uri": "a.glb"}, "output": {"background": [0, 0, -1, 1]}})", "/output/background/2"}),
    [](const auto& info) { return info.param.name; });

TEST(SceneValidation, ReportsEveryProblemAtOnce) {
  const auto problems = problemsOf(R"({"model": {"uri": "a.glb"}, "ambient": {"intensity": -1}, "output": {"width": 0, "tonemap": "x"}})");
  EXPECT_TRUE(hasPointer(problems, "/ambient/intensity"));
  EXPECT_TRUE(hasPointer(problems, "/output/width"));
  EXPECT_TRUE(hasPointer(problems, "/output/tonemap"));
}

TEST(SceneValidation, EnumErrorsListTheAllowedValues) {
  const auto problems = problemsOf(R"({"model": {"uri": "a.glb"}, "output": {"antialias": "msaa"}})");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].message.find("ssaa4"), std::string::npos) << problems[0].message;
}

TEST(SceneValidation, OverflowingNumberIsNamed) {
  const auto problems = problemsOf(R"({"model": {"uri": "a.glb"}, "ambient": {"intensity": 1e999}})");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].message.find("1e999"), std::string::npos) << problems[0].message;
}

// Issue 13, item 3: the value's pointer, and where it is in the text.
TEST(SceneValidation, AnUnreadableNumberIsNamedByItsPointerLineAndColumn) {
  const auto problems = problemsOf("{\n  \"model\": {\"uri\": \"a.glb\"},\n  \"lights\": [{\"type\": \"point\", \"intensity\": 1e999}]\n}");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].pointer, "/lights/0/intensity");
  EXPECT_NE(problems[0].message.find("line 3, column 45"), std::string::npos) << problems[0].message;
}

// issue 29: the preview page showed "[json.exception.parse_error.101]" for a file that was not JSON.
TEST(SceneValidation, MalformedJsonIsSaidInWordsWithoutTheParsersExceptionId) {
  const auto problems = problemsOf("{\n  \"model\": ");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].message.find("json.exception"), std::string::npos) << problems[0].message;
  EXPECT_NE(problems[0].message.find("line 2, column 12: malformed JSON: syntax error"), std::string::npos) << problems[0].message;
}

TEST(SceneValidation, DeepNestingIsRefused) {
  std::string deep = R"({"model": {"uri": "a.glb"}, "x": )" + std::string(100000, '[') + std::string(100000, ']') + "}";
  EXPECT_FALSE(problemsOf(deep).empty());
}

TEST(SceneValidation, DefaultsAreTheSpecs) {
  const SceneDescription s = parseScene(R"({"model": {"uri": "a.glb"}})");
  const auto& f = std::get<FramingCamera>(s.camera);
  EXPECT_EQ(f.azimuth, 30);
  EXPECT_EQ(f.elevation, 15);
  EXPECT_EQ(f.yfov, 35);
  EXPECT_EQ(f.padding, 0.05);
  EXPECT_FALSE(s.lights.has_value());
  EXPECT_EQ(s.ambientIntensity, 0.03);
  EXPECT_EQ(s.output.width, 512);
  EXPECT_EQ(s.output.tonemap, Tonemap::KhrPbrNeutral);
  EXPECT_EQ(s.output.antialias, Antialias::Fxaa);
  EXPECT_EQ(s.output.quality, 90);
}

TEST(SceneValidation, TranslucencyDefaultsAndNull) {
  const SceneDescription s = parseScene(
      R"({"model": {"uri": "a.glb"}, "materials": [{"match": "*", "translucency": {}}, {"match": {"index": 0}, "translucency": null}]})");
  const Translucency& t = **s.materials[0].translucency;
  EXPECT_EQ(t.power, 4);
  EXPECT_EQ(t.distortion, 0.2);
  EXPECT_EQ(t.wrap, glm::dvec3(0));
  EXPECT_FALSE(t.thickness.has_value());
  EXPECT_FALSE(s.materials[1].translucency->has_value());
}

// A texture slot absent is unchanged, null removed, an object replaced (its texCoord optional);
// a replacement names a file, and a key the schema lacks is refused with its name.
TEST(SceneValidation, TextureSlotsAreKeptRemovedOrReplaced) {
  const SceneDescription s = parseScene(R"({"model": {"uri": "a.glb"}, "materials": [{"match": "*",
      "baseColorTexture": null, "normalTexture": {"uri": "n.png", "texCoord": 1}, "emissiveTexture": {"uri": "e.png"}}]})");
  const auto& textures = s.materials[0].textures;
  EXPECT_FALSE(textures[size_t(TextureSlot::MetallicRoughness)].has_value());
  EXPECT_FALSE(textures[size_t(TextureSlot::BaseColor)]->has_value());
  EXPECT_EQ(*textures[size_t(TextureSlot::Normal)], (SceneTexture{"n.png", 1}));
  EXPECT_EQ(*textures[size_t(TextureSlot::Emissive)], (SceneTexture{"e.png", std::nullopt}));
  for (const char* bad : {R"({"uri": ""})", R"({"texCoord": 0})", R"({"uri": "a.png", "texCoord": 2})", R"("a.png")"}) {
    try {
      parseScene(std::string(R"({"model": {"uri": "a.glb"}, "materials": [{"match": "*", "occlusionTexture": )") + bad + "}]}");
      ADD_FAILURE() << bad << " is refused";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("/materials/0/occlusionTexture"), std::string::npos) << e.what();
    }
  }
}

// A bake's lengths are metres; the baker's are the model's units.
TEST(SceneValidation, MetresPerUnitTurnsTheMediumsLengthsIntoModelUnits) {
  const auto bakeOf = [](const SceneDescription& s, size_t i) {
    return std::get<ThicknessBake>(*(*s.materials[i].translucency)->thickness).settings;
  };
  const SceneDescription s = parseScene(R"({"model": {"uri": "a.glb", "metresPerUnit": 0.01}, "materials": [
      {"match": "*", "translucency": {"thickness": {"bake": {"maxDistance": 0.05, "law": "transmittance", "meanFreePath": [0.001, 0.002, 0.004]}}}},
      {"match": {"index": 0}, "translucency": {"preset": "marble"}},
      {"match": {"index": 1}, "translucency": {"thickness": {"bake": {}}}}]})");
  EXPECT_EQ(s.metresPerUnit, 0.01);
  EXPECT_DOUBLE_EQ(*bakeOf(s, 0).maxDistance, 5);
  EXPECT_DOUBLE_EQ(bakeOf(s, 0).meanFreePath.b, 0.4);
  const double marble = translucencyPresets()["marble"]["thickness"]["bake"]["maxDistance"].get<double>();
  EXPECT_DOUBLE_EQ(*bakeOf(s, 1).maxDistance, marble / 0.01);
  EXPECT_FALSE(bakeOf(s, 2).maxDistance.has_value()) << "the default follows the model's bounds at any scale";
  EXPECT_EQ(parseScene(R"({"model": {"uri": "a.glb"}})").metresPerUnit, 1) << "glTF's unit is the metre";
}

TEST(SceneResolution, MatchThatSelectsNothingIsAnError) {
  auto model = sphereModel({0, 0, 0}, 1);
  const SceneDescription s = parseScene(R"({"model": {"uri": "a.glb"}, "materials": [{"match": {"name": "Skin"}}]})");
  try {
    resolveScene(s, *model);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems()[0].pointer, "/materials/0/match");
  }
}

TEST(SceneResolution, GltfCameraOutOfRange) {
  auto model = sphereModel({0, 0, 0}, 1);
  const SceneDescription s = parseScene(R"({"model": {"uri": "a.glb"}, "camera": {"gltfCamera": 3}})");
  EXPECT_THROW(resolveScene(s, *model), InputError);
}

// Framing fills the image's aspect (scene.md camera.frame): the vertex nearest an edge lies on
// the padding of the limiting side, every other inside, the extent centred. A 4 x 1 x 1 box
// looked at along -Z fills the width of a wide image and of a square one; along -X (its 1 x 1
// end), the height of the wide one; perspective and orthographic alike.
TEST(SceneResolution, FramingFillsTheImagesAspect) {
  auto model = boxModel({1, 2, 3}, {2, 0.5, 0.5});
  struct Case {
    const char* frame;
    int width, height;
    double x, y;  // the largest |ndc| expected across and up, 0: below the limit
  };
  for (const Case& c : {Case{R"({"azimuth": 0, "elevation": 0, "padding": 0.1})", 200, 100, 0.8, 0},
                        Case{R"({"azimuth": 0, "elevation": 0, "padding": 0.1})", 100, 100, 0.8, 0},
                        Case{R"({"azimuth": 90, "elevation": 0, "padding": 0.1})", 200, 100, 0, 0.8},
                        Case{R"({"azimuth": 0, "elevation": 0, "padding": 0.1, "projection": "orthographic"})", 200, 100, 0.8, 0},
                        Case{R"({"azimuth": 90, "elevation": 0, "padding": 0.1, "projection": "orthographic"})", 200, 100, 0, 0.8}}) {
    const SceneDescription s =
        parseScene(R"({"model": {"uri": "a.glb"}, "camera": {"frame": )" + std::string(c.frame) + R"(}, "output": {"width": )" +
                   std::to_string(c.width) + R"(, "height": )" + std::to_string(c.height) + "}}");
    const ResolvedScene r = resolveScene(s, *model);
    glm::dvec2 lo(1e9), hi(-1e9);
    for (const Vertex& v : model->vertices) {
      const glm::dvec4 clip = r.camera.viewProjection() * glm::dvec4(glm::dvec3(v.position), 1.0);
      lo = glm::min(lo, glm::dvec2(clip) / clip.w);
      hi = glm::max(hi, glm::dvec2(clip) / clip.w);
    }
    const std::string what = std::string(c.frame) + " at " + std::to_string(c.width) + "x" + std::to_string(c.height);
    EXPECT_NEAR(lo.x, -hi.x, 1e-6) << what << ": centred across";
    EXPECT_NEAR(lo.y, -hi.y, 1e-6) << what << ": centred up";
    if (c.x) EXPECT_NEAR(hi.x, c.x, 1e-6) << what;
    if (c.y) EXPECT_NEAR(hi.y, c.y, 1e-6) << what;
    EXPECT_LE(hi.x, 0.8 + 1e-6) << what;
    EXPECT_LE(hi.y, 0.8 + 1e-6) << what;
  }
}

// A sphere's framing is the distance at which it just fits the narrower side.
TEST(SceneResolution, FramingFitsTheBoundingSphere) {
  auto model = sphereModel({1, 2, 3}, 2);
  const SceneDescription s =
      parseScene(R"({"model": {"uri": "a.glb"}, "camera": {"frame": {"azimuth": 0, "elevation": 0, "yfov": 60, "padding": 0}}})");
  const ResolvedScene r = resolveScene(s, *model);
  // Distance r / sin(fov/2) = 2 / 0.5 = 4 along +Z from the centre.
  EXPECT_NEAR(r.camera.eye.z - model->bounds.center.z, 4.0, 1e-3);
  EXPECT_NEAR(r.camera.eye.x, model->bounds.center.x, 1e-9);
}

// ---- validation is linear in the input (issue 9): long arrays are refused by their length
// before the validator looks at each item, and the list of problems is bounded.

double secondsToRefuse(const std::string& json, const std::string& pointer) {
  const auto start = std::chrono::steady_clock::now();
  const auto problems = problemsOf(json);
  EXPECT_TRUE(hasPointer(problems, pointer)) << describe(problems).substr(0, 500);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string repeated(const std::string& item, size_t n) {
  std::string list = "[";
  for (size_t i = 0; i < n; ++i) list += (i ? "," : "") + item;
  return list + "]";
}

TEST(SceneLimits, ThousandDuplicateAovsAreRefusedAtOnce) {
  EXPECT_LT(secondsToRefuse(R"({"model": {"uri": "m.glb"}, "output": {"format": "exr", "aovs": )" + repeated("\"albedo\"", 1000) + "}}",
                            "/output/aovs"),
            1.0);
  EXPECT_TRUE(
      hasPointer(problemsOf(R"({"model": {"uri": "m.glb"}, "output": {"format": "exr", "aovs": ["depth", "depth"]}})"), "/output/aovs"));
}

TEST(SceneLimits, HundredThousandLightsOrMaterialsAreRefusedAtOnce) {
  EXPECT_LT(secondsToRefuse(R"({"model": {"uri": "m.glb"}, "lights": )" + repeated(R"({"type": "bogus"})", 100000) + "}", "/lights"), 1.0);
  EXPECT_LT(secondsToRefuse(R"({"model": {"uri": "m.glb"}, "materials": )" + repeated(R"({"match": 7})", 100000) + "}", "/materials"), 1.0);
}

TEST(SceneLimits, SixtyFourLightsAreAllowed) {
  EXPECT_TRUE(
      problemsOf(R"({"model": {"uri": "m.glb"}, "lights": )" + repeated(R"({"type": "point", "position": [0, 1, 0]})", 64) + "}").empty());
}

TEST(SceneLimits, TheListOfProblemsIsBounded) {
  EXPECT_LE(problemsOf(R"({"model": {"uri": "m.glb"}, "lights": )" + repeated(R"({"type": "bogus"})", 64) + "}").size(), 100u);
}

TEST(SceneLimits, DeepNestingIsRefusedBeforeAnyTreeIsBuilt) {
  EXPECT_LT(secondsToRefuse(R"({"model": {"uri": "m.glb"}, "extras": )" + std::string(100000, '[') + std::string(100000, ']') + "}", ""),
            1.0);
}

}  // namespace
}  // namespace lucent
