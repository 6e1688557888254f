// The reproducers of the hostile-input review (issue 9), each refused quickly, naming the
// field, without reading outside the file or allocating what the file merely claims.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>

#include <sys/resource.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "glb_container.h"
#include "model.h"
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

// Loads `bytes` and expects an InputError whose text holds `needle`, within a second and
// without the process's peak memory growing by more than 64 MiB.
void expectRefused(const std::vector<uint8_t>& bytes, const std::string& needle, const FileResolver& files = DirectoryResolver("")) {
  const double rssBefore = peakRssMiB();
  const auto start = std::chrono::steady_clock::now();
  Warnings w;
  try {
    loadModel(bytes, "hostile.glb", files, w);
    ADD_FAILURE() << "accepted; expected an error naming " << needle;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
  EXPECT_LT(peakRssMiB() - rssBefore, 64.0);
}

TEST(HostileGltf, TheTriangleItselfLoads) {
  Warnings w;
  EXPECT_EQ(loadModel(glbOf(triangle()), "t.glb", DirectoryResolver(""), w)->triangleCount(), 1u);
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
  g["accessors"][0]["sparse"] = {{"count", 1},
                                 {"indices", {{"bufferView", 1}, {"byteOffset", -4}, {"componentType", 5125}}},
                                 {"values", {{"bufferView", 1}}}};
  expectRefused(glbOf(g), "/accessors/0/sparse/indices/byteOffset");
  g["accessors"][0]["sparse"]["indices"]["byteOffset"] = 0;
  for (int64_t count : {int64_t(-1), int64_t(1) << 30}) {
    g["accessors"][0]["sparse"]["count"] = count;
    expectRefused(glbOf(g), "/accessors/0/sparse/count");
  }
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
