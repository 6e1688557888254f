// Animation time (scene.md "model.animation"): the loader's pose held to a second evaluation
// of the same glTF (reference_animation.h) at several times, on the Khronos samples that
// animate a skin (CesiumMan) and morph weights (AnimatedMorphCube), and on generated files for
// what those do not have: every interpolation on every path, eight joints a vertex, eight
// targets, default weights, and files whose animation cannot be evaluated.
#include <chrono>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>

#include "budget_scale.h"
#include "core/file_resolver.h"
#include "gltf/glb_container.h"
#include "gltf/gltf_loader.h"
#include "gpu_test.h"
#include "model/model.h"
#include "renderer/reference_animation.h"

namespace lucent::test {
namespace {

using nlohmann::json;

// A glTF written in the test: JSON and one binary buffer of accessors appended to it.
struct GeneratedGltf {
  json gltf = {{"asset", {{"version", "2.0"}}}, {"scene", 0}, {"scenes", {{{"nodes", json::array()}}}}};
  std::vector<uint8_t> bin;

  // An accessor of `values` as `type` (SCALAR, VEC3, VEC4, MAT4) of floats, or of unsigned
  // bytes (componentType 5121); its bytes 4-aligned in the buffer.
  int accessor(const std::vector<float>& values, const std::string& type, int componentType = 5126) {
    const size_t offset = bin.size();
    for (float v : values) {
      if (componentType == 5126) {
        const auto* p = reinterpret_cast<const uint8_t*>(&v);
        bin.insert(bin.end(), p, p + 4);
      } else {
        bin.push_back(static_cast<uint8_t>(v));
      }
    }
    while (bin.size() % 4) bin.push_back(0);
    const size_t comps = type == "SCALAR" ? 1 : type == "VEC3" ? 3 : type == "VEC4" ? 4 : 16;
    gltf["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bin.size() - offset}});
    json a = {
        {"bufferView", gltf["bufferViews"].size() - 1}, {"componentType", componentType}, {"count", values.size() / comps}, {"type", type}};
    if (type == "SCALAR" && componentType == 5126) {
      a["min"] = {*std::min_element(values.begin(), values.end())};
      a["max"] = {*std::max_element(values.begin(), values.end())};
    }
    gltf["accessors"].push_back(a);
    return static_cast<int>(gltf["accessors"].size()) - 1;
  }
  // A root node, as the default scene draws it.
  int rootNode(json node) {
    gltf["nodes"].push_back(std::move(node));
    const int n = static_cast<int>(gltf["nodes"].size()) - 1;
    gltf["scenes"][0]["nodes"].push_back(n);
    return n;
  }
  // A channel of `animation`: `node`'s `path` keyed at `times` by `values` (three a keyframe for
  // CUBICSPLINE: in-tangent, value, out-tangent).
  void channel(int node, const std::string& path, const std::string& interpolation, const std::vector<float>& times,
               const std::vector<float>& values, const std::string& type, int animation = 0) {
    json& a = gltf["animations"][animation];
    a["samplers"].push_back({{"input", accessor(times, "SCALAR")}, {"output", accessor(values, type)}, {"interpolation", interpolation}});
    a["channels"].push_back({{"sampler", a["samplers"].size() - 1}, {"target", {{"node", node}, {"path", path}}}});
  }
  std::vector<uint8_t> glb() {
    gltf["buffers"] = {{{"byteLength", bin.size()}}};
    return assembleGlb(gltf.dump(), bin);
  }
};

// A quad of two triangles in the xy plane, its positions shared by the meshes that use it.
int quadMesh(GeneratedGltf& g, json primitive = json::object()) {
  static const std::vector<float> quad = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  primitive["attributes"]["POSITION"] = g.accessor(quad, "VEC3");
  primitive["indices"] = g.accessor({0, 1, 2, 0, 2, 3}, "SCALAR", 5121);
  g.gltf["meshes"].push_back({{"primitives", {primitive}}});
  return static_cast<int>(g.gltf["meshes"].size()) - 1;
}

// The model's vertices against the reference's, every vertex every node's mesh draws, at
// `clipTime`; the largest distance, relative to the model's radius.
double largestDeparture(const std::vector<uint8_t>& glb, const std::optional<std::pair<int, double>>& clipTime) {
  Warnings w;
  std::optional<AnimationTime> pose;
  if (clipTime) pose = AnimationTime{clipTime->first, clipTime->second};
  const auto model = loadModel(glb, "animated.glb", DirectoryResolver(""), w, {}, Cancellation::none(), pose);
  const ReferenceGltf reference = readReferenceGlb(glb);
  double worst = 0;
  size_t compared = 0;
  for (size_t n = 0; n < reference.json["nodes"].size(); ++n) {
    const json& node = reference.json["nodes"][n];
    if (!node.contains("mesh")) continue;
    for (const Primitive& p : model->primitives) {
      if (p.gltfMesh != node["mesh"].get<int>()) continue;
      const std::vector<glm::dvec3> expected = referencePositions(reference, static_cast<int>(n), p.gltfPrimitive, clipTime);
      for (uint32_t i = p.firstIndex; i < p.firstIndex + p.indexCount; ++i) {
        const uint32_t v = model->indices[i];
        worst = std::max(worst, glm::length(glm::dvec3(model->vertices[v].position) - expected[model->vertexSource[v]]));
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 0u);
  return worst / model->bounds.radius;
}

std::vector<uint8_t> asset(const std::string& relative) { return readFile(assetsDir() + "/" + relative); }

TEST(Animation, CesiumMansSkinFollowsItsWalkAtSeveralTimes) {
  const std::vector<uint8_t> man = asset("CesiumMan/CesiumMan.glb");
  EXPECT_LT(largestDeparture(man, std::nullopt), 1e-5);
  for (double t : {0.0, 0.37, 1.0, 1.61, 2.0, 5.0}) EXPECT_LT(largestDeparture(man, std::pair{0, t}), 1e-5) << "at " << t << " s";
}

TEST(Animation, AnimatedMorphCubesWeightsAtSeveralTimes) {
  const std::vector<uint8_t> cube = asset("AnimatedMorphCube/AnimatedMorphCube.glb");
  for (double t : {0.0, 0.9, 2.1, 3.3, 4.2}) EXPECT_LT(largestDeparture(cube, std::pair{0, t}), 1e-5) << "at " << t << " s";
}

// Every interpolation on every path, as the Khronos InterpolationTest does: a quad a node.
std::vector<uint8_t> interpolationTest() {
  GeneratedGltf g;
  g.gltf["animations"] = {{{"name", "every interpolation"}, {"channels", json::array()}, {"samplers", json::array()}}};
  const std::vector<float> times = {0, 1, 2.5};
  const float turn = std::numbers::pi_v<float> * 0.47f;  // under half a turn a key: slerp's arc is the short one
  const std::vector<float> rotations = {0, 0, 0, 1, 0, std::sin(turn), 0, std::cos(turn), std::sin(turn), 0, 0, std::cos(turn)};
  const std::vector<float> cubicVec3 = {0, 0, 0, 1, 1, 1, 2, 0, 0, -1, 0, 0, 2, 3, 1, 0, 1, 0, 0, 0, 0, 1, 0.5f, 2, 0, 0, 0};
  std::vector<float> cubicRotations;
  for (int k = 0; k < 3; ++k) {
    const std::vector<float> tangent = {0.1f * k, 0, 0.2f, 0};
    cubicRotations.insert(cubicRotations.end(), tangent.begin(), tangent.end());
    cubicRotations.insert(cubicRotations.end(), rotations.begin() + 4 * k, rotations.begin() + 4 * k + 4);
    cubicRotations.insert(cubicRotations.end(), tangent.begin(), tangent.end());
  }
  for (const char* interpolation : {"STEP", "LINEAR", "CUBICSPLINE"}) {
    const bool cubic = std::string(interpolation) == "CUBICSPLINE";
    for (const char* path : {"translation", "rotation", "scale"}) {
      const int node = g.rootNode({{"mesh", quadMesh(g)}, {"translation", {0, 0, -3}}});
      const bool rotation = std::string(path) == "rotation";
      const std::vector<float> linearVec3 = {1, 1, 1, 2, 0.5f, 1, 0.5f, 3, 2};
      g.channel(node, path, interpolation, times, rotation ? (cubic ? cubicRotations : rotations) : (cubic ? cubicVec3 : linearVec3),
                rotation ? "VEC4" : "VEC3");
    }
  }
  return g.glb();
}

TEST(Animation, StepLinearAndCubicSplineOnTranslationRotationAndScale) {
  const std::vector<uint8_t> glb = interpolationTest();
  EXPECT_LT(largestDeparture(glb, std::nullopt), 1e-6);
  for (double t : {0.0, 0.3, 1.0, 1.75, 2.5, 9.0}) EXPECT_LT(largestDeparture(glb, std::pair{0, t}), 1e-5) << "at " << t << " s";
}

// The loader against a closed form: LINEAR rotation halfway between the identity and 0.94 pi
// about y is 0.47 pi about y, which takes the quad's (1, 0, 0) corner there.
TEST(Animation, LinearRotationHalfwayIsHalfTheAngle) {
  Warnings w;
  const auto model = loadModel(interpolationTest(), "i.glb", DirectoryResolver(""), w, {}, Cancellation::none(), AnimationTime{0, 0.5});
  const Primitive& linearRotation = model->primitives[4];  // the second interpolation's second path
  ASSERT_EQ(linearRotation.gltfMesh, 4);
  const double angle = std::numbers::pi * 0.47;
  bool found = false;
  for (uint32_t i = linearRotation.firstIndex; i < linearRotation.firstIndex + linearRotation.indexCount; ++i)
    if (model->vertexSource[model->indices[i]] == 1) {
      const glm::dvec3 p = model->vertices[model->indices[i]].position;
      EXPECT_NEAR(p.x, std::cos(angle), 1e-6);
      EXPECT_NEAR(p.z, -3 - std::sin(angle), 1e-6);
      found = true;
    }
  EXPECT_TRUE(found);
}

// Slerp takes the shorter arc: from 0.9 pi about x to the negated quaternion of 1.1 pi about x
// (the same rotation), halfway is pi about x, which takes the quad's (0, 1, 0) corner to
// (0, -1, 0); the long way round would leave it near where it is.
TEST(Animation, LinearRotationTakesTheShorterArc) {
  GeneratedGltf g;
  g.gltf["animations"] = {{{"channels", json::array()}, {"samplers", json::array()}}};
  const double a = std::numbers::pi * 0.45, b = std::numbers::pi * 0.55;
  const int node = g.rootNode({{"mesh", quadMesh(g)}});
  g.channel(node, "rotation", "LINEAR", {0, 1},
            {float(std::sin(a)), 0, 0, float(std::cos(a)), -float(std::sin(b)), 0, 0, -float(std::cos(b))}, "VEC4");
  Warnings w;
  const auto model = loadModel(g.glb(), "arc.glb", DirectoryResolver(""), w, {}, Cancellation::none(), AnimationTime{0, 0.5});
  for (size_t v = 0; v < model->vertices.size(); ++v)
    if (model->vertexSource[v] == 3) EXPECT_NEAR(glm::distance(glm::dvec3(model->vertices[v].position), glm::dvec3(0, -1, 0)), 0, 1e-6);
}

// Eight joints a vertex (JOINTS_0/WEIGHTS_0 and JOINTS_1/WEIGHTS_1), each joint moved by the
// animation, and eight morph targets under the skin, weighted by the mesh's defaults, then by
// the animation's LINEAR and CUBICSPLINE weights.
std::vector<uint8_t> eightJointsAndEightTargets(bool animateWeights) {
  GeneratedGltf g;
  g.gltf["animations"] = {{{"name", "flex"}, {"channels", json::array()}, {"samplers", json::array()}}};
  json primitive;
  std::vector<float> joints0, joints1, weights0, weights1;
  for (int v = 0; v < 4; ++v) {
    for (int k = 0; k < 4; ++k) {
      joints0.push_back(static_cast<float>((v + k) % 8));
      joints1.push_back(static_cast<float>((v + k + 4) % 8));
      weights0.push_back(0.05f + 0.02f * k + 0.01f * v);
      weights1.push_back(0.2f - 0.02f * k - 0.01f * v);
    }
  }
  primitive["attributes"] = {{"JOINTS_0", g.accessor(joints0, "VEC4", 5121)},
                             {"JOINTS_1", g.accessor(joints1, "VEC4", 5121)},
                             {"WEIGHTS_0", g.accessor(weights0, "VEC4")},
                             {"WEIGHTS_1", g.accessor(weights1, "VEC4")}};
  std::vector<float> defaults;
  for (int k = 0; k < 8; ++k) {
    std::vector<float> delta(12, 0.0f);
    delta[(k * 5) % 12] = 0.1f * (k + 1);
    primitive["targets"].push_back({{"POSITION", g.accessor(delta, "VEC3")}});
    defaults.push_back(0.1f * k);
  }
  const int mesh = quadMesh(g, primitive);
  g.gltf["meshes"][mesh]["weights"] = defaults;
  std::vector<int> jointNodes;
  std::vector<float> inverseBind;
  for (int j = 0; j < 8; ++j) {
    const int node = g.rootNode({{"translation", {0.1 * j, 0, 0}}});
    jointNodes.push_back(node);
    const glm::dmat4 bind = glm::inverse(glm::translate(glm::dmat4(1), glm::dvec3(0.1 * j, 0.05 * j, 0)));
    for (int c = 0; c < 16; ++c) inverseBind.push_back(static_cast<float>(glm::value_ptr(bind)[c]));
    const float s = std::sin(0.2f * j), co = std::cos(0.2f * j);
    g.channel(node, "rotation", j % 2 ? "LINEAR" : "CUBICSPLINE", {0, 1},
              j % 2 ? std::vector<float>{0, 0, 0, 1, s, 0, 0, co}
                    : std::vector<float>{0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, s, 0, 0, co, 0, 0, 0, 0},
              "VEC4");
    g.channel(node, "translation", "LINEAR", {0, 1}, {0.1f * j, 0, 0, 0.1f * j, 0.3f, -0.2f * j}, "VEC3");
  }
  g.gltf["skins"] = {{{"joints", jointNodes}, {"inverseBindMatrices", g.accessor(inverseBind, "MAT4")}}};
  const int skinned = g.rootNode({{"mesh", mesh}, {"skin", 0}, {"translation", {100, 100, 100}}});  // ignored: the joints place it
  if (animateWeights) {
    std::vector<float> linear, cubic;
    for (int k = 0; k < 8; ++k) linear.push_back(0.0f);
    for (int k = 0; k < 8; ++k) linear.push_back(1.0f - 0.1f * k);
    for (int part = 0; part < 6; ++part)
      for (int k = 0; k < 8; ++k) cubic.push_back(part == 1 ? 0.2f : part == 4 ? 0.9f : 0.3f * (k % 3));
    g.channel(skinned, "weights", "LINEAR", {0, 1}, linear, "SCALAR");
    // A second skinned node of a mesh of its own (glTF allows one channel a node and path).
    const int second = g.rootNode({{"mesh", quadMesh(g, primitive)}, {"skin", 0}});
    g.channel(second, "weights", "CUBICSPLINE", {0.5f, 2}, cubic, "SCALAR");
  }
  return g.glb();
}

TEST(Animation, EightJointsAVertexAndEightMorphTargets) {
  const std::vector<uint8_t> still = eightJointsAndEightTargets(false), flexing = eightJointsAndEightTargets(true);
  EXPECT_LT(largestDeparture(still, std::nullopt), 1e-6);  // the rest pose: skinned at the nodes' own, the mesh's default weights
  for (double t : {0.0, 0.4, 0.8, 1.0, 1.5}) {
    EXPECT_LT(largestDeparture(still, std::pair{0, t}), 1e-5) << "at " << t << " s";
    EXPECT_LT(largestDeparture(flexing, std::pair{0, t}), 1e-5) << "at " << t << " s";
  }
}

// The rest pose is the file's: the mesh's default weights move its vertices, and a node's
// weights take their place.
TEST(Animation, TheRestPoseDrawsDefaultMorphWeights) {
  GeneratedGltf g;
  json primitive;
  primitive["targets"] = {{{"POSITION", g.accessor({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3")}}};
  const int mesh = quadMesh(g, primitive);
  g.gltf["meshes"][mesh]["weights"] = {0.25};
  g.rootNode({{"mesh", mesh}});
  g.rootNode({{"mesh", mesh}, {"weights", {0.75}}});
  Warnings w;
  const auto model = loadModel(g.glb(), "weights.glb", DirectoryResolver(""), w);
  ASSERT_EQ(model->primitives.size(), 2u);
  EXPECT_FLOAT_EQ(model->vertices[model->indices[model->primitives[0].firstIndex]].position.z, 0.25f);
  EXPECT_FLOAT_EQ(model->vertices[model->indices[model->primitives[1].firstIndex]].position.z, 0.75f);
}

// A clip by index or by name (a name of digits that names none is an index); an unknown one
// is refused naming the clips; the clips are listed with their keyframe spans.
TEST(Animation, ClipsAreChosenByIndexOrNameAndAnUnknownOneIsRefusedWithTheList) {
  GeneratedGltf g;
  const int node = g.rootNode({{"mesh", quadMesh(g)}});
  g.gltf["animations"] = {{{"name", "left"}, {"channels", json::array()}, {"samplers", json::array()}},
                          {{"name", "0"}, {"channels", json::array()}, {"samplers", json::array()}},
                          {{"name", "up"}, {"channels", json::array()}, {"samplers", json::array()}}};
  g.channel(node, "translation", "LINEAR", {0, 1}, {0, 0, 0, -1, 0, 0}, "VEC3", 0);
  g.channel(node, "translation", "LINEAR", {0, 2}, {0, 0, 0, 0, 0, 1}, "VEC3", 1);
  g.channel(node, "translation", "LINEAR", {0, 1}, {0, 0, 0, 0, 1, 0}, "VEC3", 2);
  const std::vector<uint8_t> glb = g.glb();
  Warnings w;
  auto load = [&](AnimationTime t) { return loadModel(glb, "i.glb", DirectoryResolver(""), w, {}, Cancellation::none(), t); };
  auto corner = [&](AnimationTime t) { return glm::dvec3(load(t)->vertices[0].position); };
  EXPECT_EQ(corner({2, 1}), glm::dvec3(0, 1, 0));
  EXPECT_EQ(corner({std::string("up"), 1}), glm::dvec3(0, 1, 0));
  EXPECT_EQ(corner({std::string("0"), 1}), glm::dvec3(0, 0, 0.5)) << "a name before an index: '0' is the second clip";
  EXPECT_EQ(corner({std::string("2"), 1}), glm::dvec3(0, 1, 0)) << "digits that name none: an index";
  EXPECT_EQ(corner({0, 1}), glm::dvec3(-1, 0, 0));
  EXPECT_EQ(clipList(load({0, 0})->animations), "0 'left' (0-1 s), 1 '0' (0-2 s), 2 'up' (0-1 s)");
  try {
    load({std::string("walk"), 0});
    ADD_FAILURE() << "an unknown clip was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/model/animation/clip: the model has no animation named 'walk' (its animations: 0 'left' "
                                         "(0-1 s), 1 '0' (0-2 s), 2 'up' (0-1 s))"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(load({3, 0}), InputError);
  EXPECT_THROW(load({0, std::nan("")}), InputError);
  EXPECT_THROW(loadModel(asset("Box/Box.glb"), "Box.glb", DirectoryResolver(""), w, {}, Cancellation::none(), AnimationTime{}), InputError);
}

// Animations that cannot be evaluated are refused naming the field, quickly, before what a
// hostile count claims is allocated.
TEST(Animation, SamplersSkinsAndTargetsThatCannotBeEvaluatedAreRefused) {
  auto expectRefused = [](std::vector<uint8_t> glb, const std::string& needle, const ModelLimits& limits = {}) {
    Warnings w;
    const auto start = std::chrono::steady_clock::now();
    try {
      loadModel(glb, "hostile.glb", DirectoryResolver(""), w, limits, Cancellation::none(), AnimationTime{0, 0.5});
      ADD_FAILURE() << "accepted; expected " << needle;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), budget(1.0));
  };
  {
    GeneratedGltf g;
    g.gltf["animations"] = {{{"channels", json::array()}, {"samplers", json::array()}}};
    g.channel(g.rootNode({{"mesh", quadMesh(g)}}), "translation", "LINEAR", {0, 2, 1}, std::vector<float>(9, 0.0f), "VEC3");
    expectRefused(g.glb(), "/animations/0/samplers/0/input: keyframe 2's time is not finite or comes before the last");
  }
  {
    GeneratedGltf g;
    g.gltf["animations"] = {{{"channels", json::array()}, {"samplers", json::array()}}};
    g.channel(g.rootNode({{"mesh", quadMesh(g)}}), "translation", "CUBICSPLINE", {0, 1}, std::vector<float>(6, 0.0f), "VEC3");
    expectRefused(g.glb(), "/animations/0/samplers/0/output: must hold 3 VEC3 a keyframe for the input's 2 keyframes");
  }
  {
    GeneratedGltf g;
    g.gltf["animations"] = {{{"channels", json::array()}, {"samplers", json::array()}}};
    g.channel(g.rootNode({{"mesh", quadMesh(g)}}), "scale", "LINEAR", {0, 1}, std::vector<float>(6, 1.0f), "VEC3");
    g.gltf["accessors"][g.gltf["accessors"].size() - 1]["count"] = uint64_t(1) << 50;  // the sampler claims 2^50 keyframes
    g.gltf["accessors"][g.gltf["accessors"].size() - 2]["count"] = uint64_t(1) << 50;
    expectRefused(g.glb(), "/animations/0/samplers/0/input: decoding the model's geometry would take more than 4096 MiB");
  }
  {
    std::vector<uint8_t> glb = eightJointsAndEightTargets(false);
    ReferenceGltf r = readReferenceGlb(glb);
    r.json["skins"][0]["joints"] = {r.json["skins"][0]["joints"][0]};  // one joint; the vertices name eight
    expectRefused(assembleGlb(r.json.dump(), r.bin), "/meshes/0/primitives/0/attributes/JOINTS_0: vertex 0 names joint 1; the skin has 1");
    r = readReferenceGlb(glb);
    r.json["accessors"][r.json["meshes"][0]["primitives"][0]["attributes"]["JOINTS_1"].get<int>()]["componentType"] = 5126;
    expectRefused(assembleGlb(r.json.dump(), r.bin), "/attributes/JOINTS_1: must be VEC4 unsigned bytes or shorts (joint indices)");
    r = readReferenceGlb(glb);
    r.json["accessors"][r.json["skins"][0]["inverseBindMatrices"].get<int>()]["count"] = 7;
    expectRefused(assembleGlb(r.json.dump(), r.bin), "/skins/0/inverseBindMatrices: must be float MAT4s, one a joint (8)");
    r = readReferenceGlb(glb);
    r.json["skins"][0]["joints"] = json::array();
    for (int j = 0; j < 1'000'000; ++j) r.json["skins"][0]["joints"].push_back(0);  // 2 MB of JSON asks 128 MB of matrices
    ModelLimits limits;
    limits.maxDecodedBytes = 64 << 20;
    expectRefused(assembleGlb(r.json.dump(), r.bin), "/skins/0/joints: decoding the model's geometry would take more than 64 MiB", limits);
  }
}

}  // namespace
}  // namespace lucent::test
