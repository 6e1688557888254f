// The reproducers of the hostile-input review (issue 9), each refused quickly, naming the
// field, without reading outside the file or allocating what the file merely claims.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>

#include <sys/resource.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "budget_scale.h"
#include "core/file_resolver.h"
#include "gltf/glb_container.h"
#include "gltf/gltf_loader.h"
#include "gpu_test.h"
#include "image/texture_decode.h"
#include "model/model.h"
#include "scratch_directory.h"

namespace lucent::test {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr uint64_t kTwo64Minus(uint64_t n) { return ~uint64_t(0) - n + 1; }

// One triangle: buffer 0 is the GLB's 36-byte binary chunk of three VEC3 positions.
json triangle() {
  return {{"asset", {{"version", "2.0"}}},
          {"buffers", {{{"byteLength", 36}}}},
          {"bufferViews", {{{"buffer", 0}, {"byteLength", 36}}}},
          {"accessors", {{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}}}},
          {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}}}}}}},
          {"nodes", {{{"mesh", 0}}}},
          {"scenes", {{{"nodes", {0}}}}},
          {"scene", 0}};
}

std::vector<uint8_t> glbOf(const json& gltf) {
  const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const auto* p = reinterpret_cast<const uint8_t*>(positions);
  return assembleGlb(gltf.dump(), std::vector<uint8_t>(p, p + sizeof(positions)));
}

// Peak resident memory of this process, in MiB.
double peakRssMiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

// Loads `bytes` (named hostile.glb or hostile.gltf by what they are) and expects an
// InputError whose text holds `needle`.
void expectInputError(const std::vector<uint8_t>& bytes, const std::string& needle, const FileResolver& files) {
  Warnings w;
  try {
    loadModel(bytes, isGlb(bytes) ? "hostile.glb" : "hostile.gltf", files, w);
    ADD_FAILURE() << "accepted; expected an error mentioning " << needle;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

// The same, within a second and without the process's peak memory growing by more than 64 MiB.
void expectRefused(const std::vector<uint8_t>& bytes, const std::string& needle, const FileResolver& files = DirectoryResolver("")) {
  const double rssBefore = peakRssMiB();
  const auto start = std::chrono::steady_clock::now();
  expectInputError(bytes, needle, files);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), budget(1.0));
  EXPECT_LT(peakRssMiB() - rssBefore, budget(64.0));
}

TEST(HostileGltf, TheTriangleItselfLoads) {
  Warnings w;
  EXPECT_EQ(loadModel(glbOf(triangle()), "t.glb", DirectoryResolver(""), w)->triangleCount(), 1u);
}

// KHR_materials_ior and KHR_materials_specular outside their ranges keep shading.md F1 finite:
// a negative index is read as 0 (f0 = 1), a negative colour as 0.
TEST(HostileGltf, ANegativeIorOrSpecularColourIsReadAsZero) {
  json g = triangle();
  g["materials"] = {
      {{"extensions", {{"KHR_materials_ior", {{"ior", -1}}}, {"KHR_materials_specular", {{"specularColorFactor", {-2, 0.5, 3}}}}}}}};
  g["meshes"][0]["primitives"][0]["material"] = 0;
  Warnings w;
  const Material m = loadModel(glbOf(g), "t.glb", DirectoryResolver(""), w)->materials[0];
  EXPECT_EQ(m.ior, 0.0f);
  EXPECT_EQ(m.specularColorFactor, glm::vec3(0, 0.5f, 3));
}

// Points and lines: a model of points alone is a model; a point with a NaN position is
// dropped, said; a mode that glTF does not define is refused, naming it.
TEST(HostileGltf, PointsAloneAreAModelAndUndefinedModesAreSkipped) {
  json g = triangle();
  g["meshes"][0]["primitives"][0]["mode"] = 0;
  Warnings w;
  const auto points = loadModel(glbOf(g), "t.glb", DirectoryResolver(""), w);
  EXPECT_EQ(points->triangleCount(), 0u);
  ASSERT_EQ(points->pointsAndLines.points.size(), 1u);
  EXPECT_EQ(points->pointsAndLines.points[0].indexCount, 3u);
  g["meshes"][0]["primitives"][0]["mode"] = 9;
  expectRefused(glbOf(g), "/meshes/0/primitives/0/mode: must be an integer from 0 to 6, got 9");
  const float nanPoint[9] = {0, 0, 0, std::nanf(""), 0, 0, 0, 1, 0};
  const auto* bytes = reinterpret_cast<const uint8_t*>(nanPoint);
  json one = triangle();
  one["meshes"][0]["primitives"][0]["mode"] = 0;
  Warnings w3;
  const auto dropped =
      loadModel(assembleGlb(one.dump(), std::vector<uint8_t>(bytes, bytes + sizeof(nanPoint))), "t.glb", DirectoryResolver(""), w3);
  EXPECT_EQ(dropped->pointsAndLines.points[0].indexCount, 2u);
  ASSERT_EQ(w3.lines.size(), 1u);
  EXPECT_NE(w3.lines[0].find("1 points with NaN or infinite positions dropped"), std::string::npos) << w3.lines[0];
}

// A point primitive's KHR_materials_variants mappings are read as a triangle's: a triangle and
// points of one material mapped differently draw two copies of it, each with its own mapping.
TEST(HostileGltf, PointsKeepTheirOwnVariantMappings) {
  json g = triangle();
  g["extensions"]["KHR_materials_variants"]["variants"] = {{{"name", "red"}}};
  g["materials"] = {{{"name", "white"}}, {{"name", "red"}}};
  json& triangles = g["meshes"][0]["primitives"][0];
  triangles["material"] = 0;
  json points = triangles;
  points["mode"] = 0;
  points["extensions"]["KHR_materials_variants"]["mappings"] = {{{"material", 1}, {"variants", {0}}}};
  g["meshes"][0]["primitives"].push_back(points);
  Warnings w;
  const auto model = loadModel(glbOf(g), "t.glb", DirectoryResolver(""), w);
  ASSERT_EQ(model->pointsAndLines.points.size(), 1u);
  const int drawn = model->pointsAndLines.points[0].material;
  EXPECT_NE(drawn, model->primitives[0].material) << "a copy of 'white' for the points' mapping";
  EXPECT_EQ(model->materials[drawn].copyOf, 0);
  EXPECT_EQ(model->variantMaterials[drawn], (Model::VariantMapping{{0, 1}}));
  EXPECT_TRUE(model->variantMaterials[model->primitives[0].material].empty());
}

// A point primitive copies all of its POSITION accessor's vertices at every placement, used
// or not: one index over 20,000 positions, placed by 50 nodes, builds 84 MB of vertices, and is
// charged them against the geometry budget before any is built.
TEST(HostileGltf, PointsAreChargedForEveryVertexTheyCopy) {
  const std::vector<float> positions(3 * 20000, 0.5f);
  const auto* bytes = reinterpret_cast<const uint8_t*>(positions.data());
  std::vector<uint8_t> bin(bytes, bytes + positions.size() * sizeof(float));
  bin.resize(bin.size() + 4, 0);  // one index, 0
  json g = triangle();
  g["buffers"][0]["byteLength"] = bin.size();
  g["bufferViews"] = json::array({{{"buffer", 0}, {"byteLength", 240000}}, {{"buffer", 0}, {"byteOffset", 240000}, {"byteLength", 4}}});
  g["accessors"][0]["count"] = 20000;
  g["accessors"].push_back({{"bufferView", 1}, {"componentType", 5125}, {"count", 1}, {"type", "SCALAR"}});
  g["meshes"][0]["primitives"][0]["indices"] = 1;
  g["meshes"][0]["primitives"][0]["mode"] = 0;
  g["nodes"] = json::array();
  g["scenes"][0]["nodes"] = json::array();
  for (int i = 0; i < 50; ++i) {
    g["nodes"].push_back({{"mesh", 0}});
    g["scenes"][0]["nodes"].push_back(i);
  }
  ModelLimits limits;
  limits.maxDecodedBytes = 64ull << 20;
  Warnings w;
  try {
    loadModel(assembleGlb(g.dump(), bin), "points.glb", DirectoryResolver(""), w, limits);
    ADD_FAILURE() << "accepted 84 MB of vertices under a 64 MiB budget";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("decoding the model's geometry would take more than 64 MiB"), std::string::npos) << e.what();
  }
}

// KHR_materials_sheen's factors are in [0, 1] (its schema): a file's values outside are drawn at
// the nearest bound, so that H5's share of the base stays in [0, 1]; a colour that is not three
// numbers is refused, naming it.
TEST(HostileGltf, SheenFactorsOutsideTheirRangeAreClamped) {
  json g = triangle();
  g["materials"] = {{{"extensions", {{"KHR_materials_sheen", {{"sheenColorFactor", {2, -1, 0.5}}, {"sheenRoughnessFactor", 7}}}}}}};
  g["meshes"][0]["primitives"][0]["material"] = 0;
  Warnings w;
  const Material m = loadModel(glbOf(g), "t.glb", DirectoryResolver(""), w)->materials[0];
  EXPECT_EQ(m.sheenColorFactor, glm::vec3(1, 0, 0.5f));
  EXPECT_EQ(m.sheenRoughnessFactor, 1.0f);
  g["materials"][0]["extensions"]["KHR_materials_sheen"]["sheenColorFactor"] = {1, "red", 0};
  expectRefused(glbOf(g), "/materials/0/extensions/KHR_materials_sheen/sheenColorFactor");
}

// KHR_materials_variants: more variants than kMaxVariants are refused before any is read, and a
// mapping's material or variant out of range is refused naming it.
TEST(HostileGltf, VariantsPastTheLimitOrOutOfRangeAreRefused) {
  json g = triangle();
  g["materials"] = {json::object()};
  g["meshes"][0]["primitives"][0]["material"] = 0;
  g["extensions"]["KHR_materials_variants"]["variants"] = json::array();
  for (size_t i = 0; i <= kMaxVariants; ++i) g["extensions"]["KHR_materials_variants"]["variants"].push_back({{"name", "v"}});
  expectRefused(glbOf(g), "/extensions/KHR_materials_variants/variants: 4097 variants; at most 4096");
  g["extensions"]["KHR_materials_variants"]["variants"] = {{{"name", "a"}}};
  json& mappings = g["meshes"][0]["primitives"][0]["extensions"]["KHR_materials_variants"]["mappings"];
  mappings = {{{"material", 7}, {"variants", {0}}}};
  expectRefused(glbOf(g), "/meshes/0/primitives/0/extensions/KHR_materials_variants/mappings/0/material: material index out of range");
  mappings = {{{"material", 0}, {"variants", {3}}}};
  expectRefused(glbOf(g), "/meshes/0/primitives/0/extensions/KHR_materials_variants/mappings/0/variants/0: variant index out of range");
}

TEST(HostileGltf, WrappingBufferViewOffsetIsRefused) {
  json g = triangle();
  g["bufferViews"][0]["byteOffset"] = kTwo64Minus(16);
  expectRefused(glbOf(g), "/bufferViews/0");
  g["bufferViews"][0]["byteOffset"] = uint64_t(1) << 63;
  g["bufferViews"][0]["byteLength"] = (uint64_t(1) << 63) + 36;
  expectRefused(glbOf(g), "/bufferViews/0");
}

TEST(HostileGltf, WrappingAccessorOffsetIsRefused) {
  json g = triangle();
  g["accessors"][0]["byteOffset"] = kTwo64Minus(28);
  expectRefused(glbOf(g), "/accessors/0");
  g["accessors"][0]["byteOffset"] = 0;
  g["bufferViews"][0]["byteStride"] = 12;
  g["accessors"][0]["count"] = (uint64_t(1) << 62) + 1;  // stride * (count - 1) wraps
  expectRefused(glbOf(g), "/accessors/0");
}

TEST(HostileGltf, WrappingSparseAccessorIsRefused) {
  json g = triangle();
  g["bufferViews"].push_back({{"buffer", 0}, {"byteLength", 36}});
  // tinygltf reads these as int: -4 is the 2^64 - 4 the old bounds check wrapped on.
  g["accessors"][0]["sparse"] = {
      {"count", 1}, {"indices", {{"bufferView", 1}, {"byteOffset", -4}, {"componentType", 5125}}}, {"values", {{"bufferView", 1}}}};
  expectRefused(glbOf(g), "/accessors/0/sparse/indices/byteOffset");
  g["accessors"][0]["sparse"]["indices"]["byteOffset"] = 0;
  for (int64_t count : {int64_t(-1), int64_t(1) << 30}) {
    g["accessors"][0]["sparse"]["count"] = count;
    expectRefused(glbOf(g), "/accessors/0/sparse/count");
  }
}

// The second probe (issue 24): tinygltf handed an image's bufferView to the image callback
// unchecked, and the callback copied byteLength bytes from past the BIN chunk.
TEST(HostileGltf, ImageBufferViewPastTheBinChunkIsRefused) {
  json g = triangle();
  g["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 4}, {"byteLength", 1 << 20}});
  g["images"] = {{{"bufferView", 1}, {"mimeType", "image/png"}}};
  expectRefused(glbOf(g), "hostile.glb: /bufferViews/1");
  g["bufferViews"][1] = {{"buffer", 0}, {"byteOffset", 1 << 20}, {"byteLength", 4}};
  expectRefused(glbOf(g), "hostile.glb: /bufferViews/1");
}

TEST(HostileGltf, RandomBytesAreNotAGltfRatherThanNestedTooDeep) {
  std::vector<uint8_t> bytes(1 << 20);
  std::mt19937 random(7);
  for (uint8_t& b : bytes) b = static_cast<uint8_t>(random());
  bytes[0] = '[';
  expectRefused(bytes, "not a glTF");
}

TEST(HostileGltf, AMissingFileIsReportedAsMissingNotAsAnEscape) {
  try {
    DirectoryResolver("").read("no-such-file.bin");
    FAIL() << "read a file that is not there";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("No such file"), std::string::npos) << e.what();
  }
}

// tinygltf keeps these as int: 2^62 arrived as 0 (accepted) and 2^32 as 0 (another mesh).
TEST(HostileGltf, IntegersPastTheirWidthAreRefusedNotTruncated) {
  json g = triangle();
  g["bufferViews"].push_back({{"buffer", 0}, {"byteLength", 36}});
  g["accessors"][0]["sparse"] = {
      {"count", uint64_t(1) << 62}, {"indices", {{"bufferView", 1}, {"componentType", 5125}}}, {"values", {{"bufferView", 1}}}};
  expectRefused(glbOf(g), "hostile.glb: /accessors/0/sparse/count");
  json n = triangle();
  n["nodes"][0]["mesh"] = uint64_t(1) << 32;
  expectRefused(glbOf(n), "hostile.glb: /nodes/0/mesh");
  json t = triangle();
  t["nodes"][0]["children"] = {-1};
  expectRefused(glbOf(t), "hostile.glb: /nodes/0/children/0");
}

// tinygltf (and the loader) replaced a value of the wrong type by its default without a word.
TEST(HostileGltf, WrongTypesAreRefusedNamingTheProperty) {
  json g = triangle();
  g["materials"] = {{{"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", "9"}}}}}}};
  expectRefused(glbOf(g), "hostile.glb: /materials/0/extensions/KHR_materials_emissive_strength/emissiveStrength");
  g["materials"][0] = {{"pbrMetallicRoughness", {{"baseColorFactor", {1, 0, 0}}}}};
  expectRefused(glbOf(g), "/materials/0/pbrMetallicRoughness/baseColorFactor");
  // issue 24: an unlit BLEND material of baseColorFactor 1e308 wrote Inf into the EXR.
  g["materials"][0] = {{"pbrMetallicRoughness", {{"baseColorFactor", {1e308, 0, 0, 1}}}}};
  expectRefused(glbOf(g), "/materials/0/pbrMetallicRoughness/baseColorFactor");
  g["materials"][0] = {{"emissiveTexture", {{"index", 0}, {"extensions", {{"KHR_texture_transform", {{"rotation", "half"}}}}}}}};
  expectRefused(glbOf(g), "/materials/0/emissiveTexture/extensions/KHR_texture_transform/rotation");
  // extras are the application's own: anything goes there.
  g["materials"][0] = {{"extras", {{"fooTexture", {{"index", "not checked"}}}}}};
  g["meshes"][0]["primitives"][0]["material"] = 0;
  Warnings w;
  EXPECT_EQ(loadModel(glbOf(g), "extras.glb", DirectoryResolver(""), w)->triangleCount(), 1u);
}

TEST(HostileGltf, HugeIndexCountIsRefusedNamingTheAccessor) {
  json g = triangle();
  g["bufferViews"].push_back({{"buffer", 0}, {"byteLength", 36}});
  g["accessors"].push_back({{"bufferView", 1}, {"componentType", 5125}, {"count", (uint64_t(1) << 62) + 1}, {"type", "SCALAR"}});
  g["meshes"][0]["primitives"][0]["indices"] = 1;
  expectRefused(glbOf(g), "hostile.glb: /accessors/1/count");
}

TEST(HostileGltf, DeepJsonIsRefusedBeforeTinygltfRecursesIntoIt) {
  std::string text = triangle().dump();
  text.pop_back();
  text += ",\"extras\":" + std::string(20000, '[') + std::string(20000, ']') + "}";
  expectRefused(assembleGlb(text, std::vector<uint8_t>(36, 0)), "nested deeper than 64");
}

TEST(HostileGltf, NodeDagWithExponentiallyManyPathsIsRefused) {
  json g = triangle();
  g["nodes"] = json::array();
  for (int i = 0; i < 41; ++i) g["nodes"].push_back(i < 40 ? json{{"children", {i + 1, i + 1}}} : json{{"mesh", 0}});
  expectRefused(glbOf(g), "node instances");
}

// EXT_mesh_gpu_instancing over the triangle: its three positions as three instances' offsets.
json instancedTriangle() {
  json g = triangle();
  g["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"] = {{"TRANSLATION", 0}};
  return g;
}

TEST(HostileGltf, GpuInstancesAreDrawnAndTheirAttributesChecked) {
  Warnings w;
  EXPECT_EQ(loadModel(glbOf(instancedTriangle()), "t.glb", DirectoryResolver(""), w)->triangleCount(), 3u);
  json g = instancedTriangle();
  g["accessors"].push_back({{"bufferView", 0}, {"componentType", 5126}, {"count", 2}, {"type", "VEC3"}});
  g["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"]["SCALE"] = 1;
  expectRefused(glbOf(g), "/nodes/0/extensions/EXT_mesh_gpu_instancing/attributes/SCALE: count differs");
  g["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"] = {{"ROTATION", 0}};
  expectRefused(glbOf(g), "ROTATION: must be a VEC4 accessor");
  g["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"] = {{"_ID", 0}};
  expectRefused(glbOf(g), "names none of TRANSLATION, ROTATION and SCALE");
}

TEST(HostileGltf, AHugeInstanceCountIsRefusedBeforeItsAccessorIsRead) {
  json g = instancedTriangle();
  g["accessors"].push_back({{"componentType", 5126}, {"count", 1000000000}, {"type", "VEC3"}});  // zero-filled: no bytes needed
  g["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"]["TRANSLATION"] = 1;
  expectRefused(glbOf(g), "node instances");
}

// Instanced geometry is read after the scene is traversed (every node's placements joined),
// yet charged as each node places it: 99,000 instances of a mesh of 10,000 triangles, each a
// primitive of its own, are refused at the first node, not after gathering 10^9 placements.
TEST(HostileGltf, ManyPrimitivesAtManyInstancesAreRefusedAsTheyArePlaced) {
  json g = instancedTriangle();
  g["accessors"].push_back({{"componentType", 5126}, {"count", 99000}, {"type", "VEC3"}});  // zero-filled: no bytes needed
  g["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"]["TRANSLATION"] = 1;
  json& primitives = g["meshes"][0]["primitives"];
  for (int k = 1; k < 10000; ++k) primitives.push_back(primitives[0]);
  expectRefused(glbOf(g), "triangles");
}

// Twenty nodes of one mesh of 5,000 primitives that all name the same accessors: one geometry,
// its 100,000 placed primitives grouped by glTF primitive in one pass (not a pass over all of
// them for each of the 5,000).
TEST(HostileGltf, AGeometryManyPrimitivesShareLoadsInLinearTime) {
  json g = triangle();
  json& primitives = g["meshes"][0]["primitives"];
  for (int k = 1; k < 5000; ++k) primitives.push_back(primitives[0]);
  g["nodes"] = json::array();
  g["scenes"][0]["nodes"] = json::array();
  for (int n = 0; n < 20; ++n) {
    g["nodes"].push_back({{"mesh", 0}, {"translation", {n, 0, 0}}});
    g["scenes"][0]["nodes"].push_back(n);
  }
  Warnings w;
  const auto start = std::chrono::steady_clock::now();
  const auto model = loadModel(glbOf(g), "t.glb", DirectoryResolver(""), w);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), budget(1.0));
  EXPECT_EQ(model->triangleCount(), 5000u * 20u);
  EXPECT_EQ(model->vertices.size(), 3u) << "one geometry";
  EXPECT_EQ(model->primitives.size(), 5000u) << "each glTF primitive drawn at its 20 instances";
}

TEST(HostileGltf, HugeZeroFilledAccessorsAreRefusedBeforeAllocation) {
  json g = triangle();
  json& attributes = g["meshes"][0]["primitives"][0]["attributes"];
  const char* names[] = {"POSITION", "NORMAL", "TANGENT", "TEXCOORD_0", "TEXCOORD_1", "COLOR_0", "_THICKNESS"};
  g["accessors"] = json::array();
  for (int i = 0; i < 7; ++i) {
    g["accessors"].push_back({{"componentType", 5126}, {"count", 100'000'000}, {"type", "VEC4"}});
    attributes[names[i]] = i;
  }
  g["accessors"][0]["type"] = "VEC3";
  expectRefused(glbOf(g), "MiB");
}

TEST(HostileGltf, WrongJsonTypesInsideCompressionExtensionsAreInputErrors) {
  json g = triangle();
  g["extensionsUsed"] = {"EXT_meshopt_compression"};
  g["bufferViews"][0]["extensions"]["EXT_meshopt_compression"] = {
      {"buffer", 0}, {"byteLength", 36}, {"byteStride", 12}, {"count", 3}, {"mode", true}};
  expectRefused(glbOf(g), "EXT_meshopt_compression/mode");

  json d = triangle();
  d["extensionsUsed"] = {"KHR_draco_mesh_compression"};
  d["meshes"][0]["primitives"][0]["indices"] = 0;
  d["meshes"][0]["primitives"][0]["mode"] = "triangles";
  d["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"] = {{"bufferView", 0}, {"attributes", {{"POSITION", 0}}}};
  expectRefused(glbOf(d), "/mode");
}

TEST(HostileGltf, OversizedJsonChunkIsRefused) {
  ModelLimits limits;
  limits.maxJsonBytes = 100;
  Warnings w;
  EXPECT_THROW(loadModel(glbOf(triangle()), "t.glb", DirectoryResolver(""), w, limits), InputError);
}

TEST(HostileGltf, CancelledLoadStops) {
  Cancellation cancel;
  cancel.cancel();
  Warnings w;
  EXPECT_THROW(loadModel(glbOf(triangle()), "t.glb", DirectoryResolver(""), w, {}, cancel), Cancelled);
}

// ---- from the first review: truncated, random and inconsistent files

std::string boxGltf() {
  const auto bytes = readFile(assetsDir() + "/Box/glTF/Box.gltf");
  return std::string(bytes.begin(), bytes.end());
}

std::vector<uint8_t> bytesOf(const std::string& s) { return {s.begin(), s.end()}; }

TEST(HostileGltf, TruncatedGlbAtEveryLength) {
  const auto glb = readFile(assetsDir() + "/Box/Box.glb");
  DirectoryResolver files(assetsDir() + "/Box");
  for (size_t len : {size_t(0), size_t(3), size_t(12), size_t(19), size_t(20), size_t(100), glb.size() / 2, glb.size() - 1}) {
    Warnings w;
    std::vector<uint8_t> cut(glb.begin(), glb.begin() + len);
    EXPECT_THROW(loadModel(cut, "cut.glb", files, w), InputError) << len;
  }
}

TEST(HostileGltf, RandomBytes) {
  DirectoryResolver files(assetsDir());
  std::mt19937 rng(7);
  for (int i = 0; i < 50; ++i) {
    std::vector<uint8_t> junk(1 + rng() % 4096);
    for (auto& b : junk) b = static_cast<uint8_t>(rng());
    if (i % 2) std::memcpy(junk.data(), "glTF", std::min<size_t>(4, junk.size()));
    Warnings w;
    EXPECT_THROW(loadModel(junk, "junk.glb", files, w), InputError);
  }
}

TEST(HostileGltf, IndexOutOfRange) {
  nlohmann::json g = nlohmann::json::parse(boxGltf());
  // Point the index accessor at the normals' bytes: float bit patterns make huge indices.
  g["accessors"][0]["bufferView"] = 1;
  g["accessors"][0]["byteOffset"] = 2;  // the high halves of the floats: 0x3f80 = 16256
  g["accessors"][0]["count"] = 36;
  DirectoryResolver files(assetsDir() + "/Box/glTF");
  expectInputError(bytesOf(g.dump()), "out of range", files);
}

TEST(HostileGltf, AccessorPastItsBuffer) {
  nlohmann::json g = nlohmann::json::parse(boxGltf());
  g["accessors"][1]["byteOffset"] = 100000;
  DirectoryResolver files(assetsDir() + "/Box/glTF");
  expectInputError(bytesOf(g.dump()), "past the end", files);
}

TEST(HostileGltf, PathEscapesAndSchemesAreRefused) {
  for (const char* uri : {"../../etc/passwd", "/etc/passwd", "file:///etc/passwd", "http://example.com/x.bin", "a/../../x.bin"}) {
    nlohmann::json g = nlohmann::json::parse(boxGltf());
    g["buffers"][0]["uri"] = uri;
    DirectoryResolver files(assetsDir() + "/Box/glTF");
    Warnings w;
    EXPECT_THROW(loadModel(bytesOf(g.dump()), "escape.gltf", files, w), InputError) << uri;
  }
}

TEST(HostileGltf, NonFinitePositionsAreDroppedWithAWarning) {
  nlohmann::json g = nlohmann::json::parse(boxGltf());
  // A tiny data: buffer with one NaN triangle and one good triangle.
  const float v[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, NAN, 0, 0, 1, 1, 0, 0, 1, 1};
  std::string raw(reinterpret_cast<const char*>(v), sizeof(v));
  static const char* b64 = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string enc;
  for (size_t i = 0; i < raw.size(); i += 3) {
    uint32_t n =
        uint8_t(raw[i]) << 16 | (i + 1 < raw.size() ? uint8_t(raw[i + 1]) << 8 : 0) | (i + 2 < raw.size() ? uint8_t(raw[i + 2]) : 0);
    enc += b64[n >> 18 & 63];
    enc += b64[n >> 12 & 63];
    enc += i + 1 < raw.size() ? b64[n >> 6 & 63] : '=';
    enc += i + 2 < raw.size() ? b64[n & 63] : '=';
  }
  nlohmann::json m = {{"asset", {{"version", "2.0"}}},
                      {"buffers", {{{"byteLength", sizeof(v)}, {"uri", "data:application/octet-stream;base64," + enc}}}},
                      {"bufferViews", {{{"buffer", 0}, {"byteLength", sizeof(v)}}}},
                      {"accessors", {{{"bufferView", 0}, {"componentType", 5126}, {"count", 6}, {"type", "VEC3"}}}},
                      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}}}}}}},
                      {"nodes", {{{"mesh", 0}}}},
                      {"scenes", {{{"nodes", {0}}}}}};
  DirectoryResolver files(assetsDir());
  Warnings w;
  auto model = loadModel(bytesOf(m.dump()), "nan.gltf", files, w);
  EXPECT_EQ(model->triangleCount(), 1u);
  ASSERT_FALSE(w.lines.empty());
  EXPECT_NE(w.lines[0].find("NaN"), std::string::npos);
}

TEST(HostileGltf, NodeCycleIsAnError) {
  nlohmann::json g = nlohmann::json::parse(boxGltf());
  g["nodes"][0]["children"] = {1};
  g["nodes"][1]["children"] = {0};
  DirectoryResolver files(assetsDir() + "/Box/glTF");
  expectInputError(bytesOf(g.dump()), "deeper than", files);
}

TEST(HostileGltf, NothingToDrawIsAnError) {
  nlohmann::json g = nlohmann::json::parse(boxGltf());
  g["meshes"][0]["primitives"][0]["attributes"].erase("POSITION");  // skipped, said: nothing is left
  DirectoryResolver files(assetsDir() + "/Box/glTF");
  expectInputError(bytesOf(g.dump()), "the default scene has no triangles, lines or points to draw", files);
}

// issue 24: a specular-glossiness conversion of an 11000^2 texture ran outside the texture
// budget and the cancellation (over 60 s, 4.3 GB). Its cost is charged from the header now.
TEST(HostileGltf, AHugeSpecularGlossinessConversionIsRefusedBeforeItAllocates) {
  const std::vector<uint8_t> png = {0x89, 'P',  'N',  'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R', 0,
                                    0,    0x2a, 0xf8, 0,   0,    0x2a, 0xf8, 8,    6, 0, 0, 0,  0,   0,   0,   0};  // 11000 x 11000 RGBA
  const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::vector<uint8_t> bin(reinterpret_cast<const uint8_t*>(positions), reinterpret_cast<const uint8_t*>(positions) + 36);
  bin.insert(bin.end(), png.begin(), png.end());
  json g = triangle();
  g["buffers"][0]["byteLength"] = bin.size();
  g["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 36}, {"byteLength", png.size()}});
  g["images"] = {{{"bufferView", 1}, {"mimeType", "image/png"}}};
  g["textures"] = {{{"source", 0}}};
  g["materials"] = {{{"extensions", {{"KHR_materials_pbrSpecularGlossiness", {{"diffuseTexture", {{"index", 0}}}}}}}}};
  g["meshes"][0]["primitives"][0]["material"] = 0;
  expectRefused(assembleGlb(g.dump(), bin), "hostile.glb: /materials/0/extensions/KHR_materials_pbrSpecularGlossiness");
  expectRefused(assembleGlb(g.dump(), bin), "would exceed the decoded texture limit");
}

TEST(HostileGltf, ImageClaimingHugeSizeIsRefusedBeforeDecoding) {
  // A PNG header claiming 100000 x 100000 pixels and nothing else.
  std::vector<uint8_t> png = {0x89, 'P',  'N',  'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R', 0,
                              1,    0x86, 0xa0, 0,   1,    0x86, 0xa0, 8,    6, 0, 0, 0,  0,   0,   0,   0};
  uint64_t budget = 1ull << 30;
  EXPECT_THROW(decodeImage(png, "bomb.png", TextureLimits{}, budget), InputError);
  EXPECT_EQ(budget, 1ull << 30);
}

class HostileRender : public GpuTest {};

TEST_F(HostileRender, TextureOfUndrawnMaterialIsNeverDecoded) {
  // BoxTextured's image replaced by garbage: fine as long as no drawn material uses it.
  nlohmann::json g = nlohmann::json::parse([] {
    auto b = readFile(assetsDir() + "/BoxTextured/glTF/BoxTextured.gltf");
    return std::string(b.begin(), b.end());
  }());
  g["images"][0]["uri"] = "data:image/png;base64,AAAA";
  g["materials"].push_back(g["materials"][0]);
  g["materials"][0].erase("pbrMetallicRoughness");  // the drawn material no longer samples it
  DirectoryResolver files(assetsDir() + "/BoxTextured/glTF");
  Warnings w;
  auto model = loadModel(bytesOf(g.dump()), "garbage-image.gltf", files, w);
  EXPECT_EQ(model->materials.size(), 2u);
  const RenderedFrame img = render(model, R"({"model": {"uri": "m"}, "output": {"width": 64, "height": 64}})");
  EXPECT_EQ(img.stats.decodedTextureBytes, 0u);
  // Drawing the material that samples it gives a clear error instead.
  nlohmann::json drawn = g;
  drawn["meshes"][0]["primitives"][0]["material"] = 1;
  auto bad = loadModel(bytesOf(drawn.dump()), "garbage-image.gltf", files, w);
  EXPECT_THROW(render(bad, R"({"model": {"uri": "m"}, "output": {"width": 64, "height": 64}})"), InputError);
}

// A texture whose header reads but whose pixels do not (a PNG cut short) fails its frame once
// the frame's textures are decoded together, and leaves none of them behind half-made: the same
// frame fails again alike, never binding an image that was not uploaded.
TEST_F(HostileRender, ATextureCutShortFailsEveryFrameAlike) {
  nlohmann::json g = nlohmann::json::parse([] {
    auto b = readFile(assetsDir() + "/BoxTextured/glTF/BoxTextured.gltf");
    return std::string(b.begin(), b.end());
  }());
  std::vector<uint8_t> png = readFile(assetsDir() + "/BoxTextured/glTF/CesiumLogoFlat.png");
  png.resize(png.size() / 2);
  g["images"].push_back({{"uri", "cut-short.png"}});
  g["textures"].push_back({{"source", 1}});
  g["materials"][0]["normalTexture"] = {{"index", 1}};
  const ScratchDirectory dir("lucent-cut-short");
  for (const auto& f : std::filesystem::directory_iterator(assetsDir() + "/BoxTextured/glTF"))
    std::filesystem::copy_file(f.path(), dir.path() / f.path().filename());
  std::ofstream(dir.path() / "cut-short.png", std::ios::binary)
      .write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
  DirectoryResolver files(dir.path().string());
  Warnings w;
  auto model = loadModel(bytesOf(g.dump()), "cut-short.gltf", files, w);
  for (int attempt = 0; attempt < 2; ++attempt) {
    try {
      render(model, R"({"model": {"uri": "m"}, "output": {"width": 64, "height": 64}})");
      FAIL() << "a texture cut short was drawn";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("could not be decoded"), std::string::npos) << e.what();
    }
  }
}

// ---- files a .gltf names (the command line's DirectoryResolver)

class HostileUris : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::create_directories(dir / "model");
    std::ofstream(dir / "model" / "ok.bin", std::ios::binary).write(reinterpret_cast<const char*>(positions), sizeof(positions));
    std::ofstream(dir / "secret.bin", std::ios::binary).write(reinterpret_cast<const char*>(positions), sizeof(positions));
  }
  std::vector<uint8_t> gltfNaming(const std::string& uri) const {
    json g = triangle();
    g["buffers"][0]["uri"] = uri;
    const std::string text = g.dump();
    return {text.begin(), text.end()};
  }
  DirectoryResolver resolver() const { return DirectoryResolver((dir / "model").string()); }

  const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  ScratchDirectory scratch{"hostile-uris"};
  const fs::path& dir = scratch.path();
};

TEST_F(HostileUris, APlainRelativeUriLoads) {
  Warnings w;
  EXPECT_EQ(loadModel(gltfNaming("ok.bin"), "m.gltf", resolver(), w)->triangleCount(), 1u);
}

TEST_F(HostileUris, ADirectoryIsRefusedByWhatItIs) { expectRefused(gltfNaming("."), "is a directory", resolver()); }

TEST_F(HostileUris, ASymbolicLinkOutOfTheDirectoryIsRefused) {
  fs::remove(dir / "model" / "link.bin");
  fs::create_symlink(dir / "secret.bin", dir / "model" / "link.bin");
  expectRefused(gltfNaming("link.bin"), "leads outside", resolver());
}

TEST_F(HostileUris, AnEncodedNulDoesNotCutThePath) { expectRefused(gltfNaming("ok.bin%00.png"), "NUL", resolver()); }

TEST_F(HostileUris, UrisArePercentDecodedOnce) {
  // "a%2541.bin" names the file "a%41.bin"; decoding twice would look for "aA.bin".
  fs::copy_file(dir / "model" / "ok.bin", dir / "model" / "a%41.bin", fs::copy_options::overwrite_existing);
  Warnings w;
  EXPECT_EQ(loadModel(gltfNaming("a%2541.bin"), "m.gltf", resolver(), w)->triangleCount(), 1u);
}

}  // namespace
}  // namespace lucent::test
