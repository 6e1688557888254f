// Compressed geometry. EXT_meshopt_compression: the shared asset decodes to exactly the
// uncompressed bunny, a model encoded here with meshoptimizer (exponential filter, triangle
// codec) round-trips, and broken compressed views are refused naming the view.
// KHR_draco_mesh_compression: the shared Draco box is the plain box to Draco's quantisation,
// and broken Draco data is refused naming the primitive.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>

#include <meshoptimizer.h>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/file_resolver.h"
#include "gltf/gltf_loader.h"
#include "gltf/gltf_rewrite.h"
#include "gpu_test.h"
#include "model/model.h"

namespace lucent::test {
namespace {

using nlohmann::json;

std::shared_ptr<const Model> loadAsset(const std::string& relative) {
  Warnings w;
  return loadModelFile(assetsDir() + "/" + relative, w);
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
    gltf = {{"asset", {{"version", "2.0"}}},
            {"extensionsUsed", {"EXT_meshopt_compression"}},
            {"extensionsRequired", {"EXT_meshopt_compression"}},
            {"buffers", {{{"uri", "packed.bin"}, {"byteLength", bin.size()}}, {{"byteLength", 72}, {"extensions", ext}}}},
            {"bufferViews",
             {{{"buffer", 1},
               {"byteOffset", 0},
               {"byteLength", 48},
               {"byteStride", 12},
               {"extensions",
                {{"EXT_meshopt_compression",
                  {{"buffer", 0},
                   {"byteOffset", 0},
                   {"byteLength", vertexData.size()},
                   {"byteStride", 12},
                   {"count", 4},
                   {"mode", "ATTRIBUTES"},
                   {"filter", "EXPONENTIAL"}}}}}},
              {{"buffer", 1},
               {"byteOffset", 48},
               {"byteLength", 24},
               {"extensions",
                {{"EXT_meshopt_compression",
                  {{"buffer", 0},
                   {"byteOffset", indexOffset},
                   {"byteLength", indexData.size()},
                   {"byteStride", 4},
                   {"count", 6},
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
  quad.gltf["bufferViews"][0]["byteLength"] = ModelLimits{}.maxDecodedBytes + 12;  // the model's geometry budget
  quad.expectRefused("decoded geometry exceeds the limit", InputErrorKind::TooLarge);
}

// ---- Draco

// Every triangle's corners, as a sorted list of rounded positions: compares meshes whose
// vertex order differs (Draco reorders points) up to `step`.
std::vector<std::array<long, 9>> triangleCorners(const Model& model, double step) {
  std::vector<std::array<long, 9>> corners;
  for (size_t t = 0; t + 2 < model.indices.size(); t += 3) {
    std::array<std::array<long, 3>, 3> tri;
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) tri[k][c] = std::lround(model.vertices[model.indices[t + k]].position[c] / step);
    std::sort(tri.begin(), tri.end());
    corners.push_back({tri[0][0], tri[0][1], tri[0][2], tri[1][0], tri[1][1], tri[1][2], tri[2][0], tri[2][1], tri[2][2]});
  }
  std::sort(corners.begin(), corners.end());
  return corners;
}

TEST(Draco, SharedBoxIsThePlainBox) {
  const auto plain = loadAsset("Box/glTF/Box.gltf");
  const auto draco = loadAsset("Box/glTF-Draco/Box.gltf");
  EXPECT_EQ(triangleCorners(*draco, 0.01), triangleCorners(*plain, 0.01));
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(draco->bounds.min[c], plain->bounds.min[c], 1e-3);
    EXPECT_NEAR(draco->bounds.max[c], plain->bounds.max[c], 1e-3);
  }
}

// The Draco box with its Box.bin served from memory, to break.
struct DracoBox {
  json gltf = json::parse(readFile(assetsDir() + "/Box/glTF-Draco/Box.gltf"));
  MemoryFiles files;
  DracoBox() { files.files["Box.bin"] = readFile(assetsDir() + "/Box/glTF-Draco/Box.bin"); }
  json& extension() { return gltf["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]; }
  void expectRefused(const std::string& needle) const {
    const std::string text = gltf.dump();
    Warnings w;
    try {
      loadModel(std::vector<uint8_t>(text.begin(), text.end()), "box.gltf", files, w);
      FAIL() << "accepted; expected an error mentioning " << needle;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  }
};

TEST(Draco, CorruptDataIsRefusedNamingThePrimitive) {
  for (size_t from : {size_t(0), size_t(8), size_t(30), size_t(60)}) {
    DracoBox box;
    auto& bin = box.files.files["Box.bin"];
    for (size_t i = from; i < bin.size(); i += 3) bin[i] ^= 0xa5;
    box.expectRefused("/meshes/0/primitives/0");
  }
}

// Draco is a third-party decoder fed hostile bytes: mutated streams load or are refused.
TEST(Draco, MutatedStreamsLoadOrAreRefused) {
  std::mt19937 rng(11);
  for (int i = 0; i < 400; ++i) {
    DracoBox box;
    auto& bin = box.files.files["Box.bin"];
    for (int flips = 1 + rng() % 4; flips > 0; --flips) bin[rng() % bin.size()] = static_cast<uint8_t>(rng());
    const std::string text = box.gltf.dump();
    Warnings w;
    try {
      loadModel(std::vector<uint8_t>(text.begin(), text.end()), "box.gltf", box.files, w);
    } catch (const InputError&) {
    }
  }
}

TEST(Draco, TruncatedBufferAndMissingAttributes) {
  DracoBox truncated;
  truncated.files.files["Box.bin"].resize(40);
  truncated.expectRefused("runs past its buffer");
  DracoBox unknownId;
  unknownId.extension()["attributes"]["POSITION"] = 7;
  unknownId.expectRefused("/attributes/POSITION");
  DracoBox noAccessor;
  noAccessor.extension()["attributes"]["TEXCOORD_0"] = 0;
  noAccessor.expectRefused("no TEXCOORD_0 accessor");
  DracoBox strips;
  strips.gltf["meshes"][0]["primitives"][0]["mode"] = 5;
  strips.expectRefused("triangle list");
}

}  // namespace
}  // namespace lucent::test
