// EXT_meshopt_compression: the shared asset decodes to exactly the uncompressed bunny, a
// model encoded here with meshoptimizer (exponential filter, triangle codec) round-trips,
// and broken compressed views are refused naming the view.
#include <gtest/gtest.h>

#include <map>

#include <meshoptimizer.h>
#include <nlohmann/json.hpp>

#include "error.h"
#include "gpu_test.h"
#include "meshopt_decode.h"
#include "model.h"

namespace lucent::test {
namespace {

using nlohmann::json;

std::shared_ptr<const Model> loadAsset(const std::string& relative) {
  const std::string path = assetsDir() + "/" + relative;
  DirectoryResolver files(assetsDir());
  Warnings w;
  return loadModel(readFile(path), path, files, w);
}

TEST(Meshopt, SharedBunnyDecodesToTheUncompressedMesh) {
  const auto plain = loadAsset("StanfordBunny-144k/bunny-144k.glb");
  const auto packed = loadAsset("StanfordBunny-144k/bunny-144k-meshopt.glb");
  ASSERT_EQ(packed->indices, plain->indices);
  ASSERT_EQ(packed->vertices.size(), plain->vertices.size());
  for (size_t i = 0; i < plain->vertices.size(); ++i) {
    ASSERT_EQ(packed->vertices[i].position, plain->vertices[i].position) << i;
    ASSERT_EQ(packed->vertices[i].normal, plain->vertices[i].normal) << i;
  }
}

class MemoryFiles : public FileResolver {
 public:
  std::map<std::string, std::vector<uint8_t>> files;
  std::vector<uint8_t> read(const std::string& uri) const override {
    auto it = files.find(uri);
    if (it == files.end()) throw InputError(uri, "no such file");
    return it->second;
  }
};

// A quad whose positions (exponential filter) and triangles are compressed into packed.bin;
// buffer 1 is the fallback the views stand for.
struct PackedQuad {
  std::vector<float> positions = {-1, -1, 0, 1, -1, 0, 1, 1, 0.5f, -1, 1, 0.25f};
  std::vector<uint32_t> indices = {0, 1, 2, 0, 2, 3};
  json gltf;
  MemoryFiles files;

  PackedQuad() {
    std::vector<uint8_t> filtered(positions.size() * 4);
    meshopt_encodeFilterExp(filtered.data(), 4, 12, 24, positions.data());
    std::vector<uint8_t> vertexData(meshopt_encodeVertexBufferBound(4, 12));
    vertexData.resize(meshopt_encodeVertexBuffer(vertexData.data(), vertexData.size(), filtered.data(), 4, 12));
    std::vector<uint8_t> indexData(meshopt_encodeIndexBufferBound(6, 4));
    indexData.resize(meshopt_encodeIndexBuffer(indexData.data(), indexData.size(), indices.data(), 6));
    std::vector<uint8_t>& bin = files.files["packed.bin"];
    bin = vertexData;
    bin.resize((bin.size() + 3) & ~size_t(3));
    const size_t indexOffset = bin.size();
    bin.insert(bin.end(), indexData.begin(), indexData.end());
    const json ext = {{"EXT_meshopt_compression", {{"fallback", true}}}};
    gltf = {
        {"asset", {{"version", "2.0"}}},
        {"extensionsUsed", {"EXT_meshopt_compression"}},
        {"extensionsRequired", {"EXT_meshopt_compression"}},
        {"buffers", {{{"uri", "packed.bin"}, {"byteLength", bin.size()}}, {{"byteLength", 72}, {"extensions", ext}}}},
        {"bufferViews",
         {{{"buffer", 1}, {"byteOffset", 0}, {"byteLength", 48}, {"byteStride", 12},
           {"extensions",
            {{"EXT_meshopt_compression",
              {{"buffer", 0}, {"byteOffset", 0}, {"byteLength", vertexData.size()}, {"byteStride", 12}, {"count", 4},
               {"mode", "ATTRIBUTES"}, {"filter", "EXPONENTIAL"}}}}}},
          {{"buffer", 1},
           {"byteOffset", 48},
           {"byteLength", 24},
           {"extensions",
            {{"EXT_meshopt_compression",
              {{"buffer", 0}, {"byteOffset", indexOffset}, {"byteLength", indexData.size()}, {"byteStride", 4}, {"count", 6},
               {"mode", "TRIANGLES"}}}}}}}},
        {"accessors",
         {{{"bufferView", 0}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}, {"min", {-1, -1, 0}}, {"max", {1, 1, 0.5}}},
          {{"bufferView", 1}, {"componentType", 5125}, {"count", 6}, {"type", "SCALAR"}}}},
        {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}}}}}}},
        {"nodes", {{{"mesh", 0}}}},
        {"scenes", {{{"nodes", {0}}}}},
        {"scene", 0}};
  }

  std::shared_ptr<const Model> load() const {
    const std::string text = gltf.dump();
    Warnings w;
    return loadModel(std::vector<uint8_t>(text.begin(), text.end()), "packed.gltf", files, w);
  }

  json& compressed(int view) { return gltf["bufferViews"][view]["extensions"]["EXT_meshopt_compression"]; }

  void expectRefused(const std::string& needle, InputErrorKind kind = InputErrorKind::Invalid) const {
    try {
      load();
      FAIL() << "accepted; expected an error mentioning " << needle;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_EQ(e.kind(), kind) << e.what();
    }
  }
};

TEST(Meshopt, EncodedQuadRoundTrips) {
  PackedQuad quad;
  const auto model = quad.load();
  // Without normals the loader gives each triangle its own (flat) vertices: compare corners.
  ASSERT_EQ(model->indices.size(), quad.indices.size());
  for (size_t i = 0; i < quad.indices.size(); ++i)
    for (int c = 0; c < 3; ++c)
      EXPECT_FLOAT_EQ(model->vertices[model->indices[i]].position[c], quad.positions[quad.indices[i] * 3 + c]) << i << "," << c;
}

TEST(Meshopt, CorruptDataIsRefusedNamingTheView) {
  PackedQuad quad;
  auto& bin = quad.files.files["packed.bin"];
  for (size_t i = 1; i < bin.size(); i += 2) bin[i] ^= 0x5a;
  quad.expectRefused("/bufferViews/0/extensions/EXT_meshopt_compression: the compressed ATTRIBUTES data is corrupt");
}

TEST(Meshopt, CompressedRangePastItsBuffer) {
  PackedQuad quad;
  quad.compressed(1)["byteOffset"] = 4096;
  quad.expectRefused("runs past its buffer");
}

TEST(Meshopt, BrokenTriangleCountAndMode) {
  PackedQuad quad;
  quad.compressed(1)["count"] = 5;
  quad.expectRefused("whole triangles");
  PackedQuad badMode;
  badMode.compressed(0)["mode"] = "STRIPS";
  badMode.expectRefused("/mode");
  PackedQuad badStride;
  badStride.compressed(0)["byteStride"] = 6;
  badStride.expectRefused("/byteStride");
}

TEST(Meshopt, UncompressedViewOfTheFallbackIsRefused) {
  PackedQuad quad;
  quad.gltf["bufferViews"][1].erase("extensions");
  quad.expectRefused("fallback");
}

TEST(Meshopt, DecodedSizeIsBounded) {
  PackedQuad quad;
  quad.gltf["bufferViews"][0]["byteLength"] = kMaxMeshoptDecodedBytes + 12;
  quad.expectRefused("MiB", InputErrorKind::TooLarge);
}

}  // namespace
}  // namespace lucent::test
