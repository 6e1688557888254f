// Instancing (Model::instances): a geometry that several nodes place, or several meshes name, is
// stored once and drawn at each placement; the image is the one its copies, each placed by the
// loader, give.
#include <algorithm>
#include <cmath>
#include <cstring>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "core/file_resolver.h"
#include "gltf/glb_container.h"
#include "gltf/gltf_loader.h"
#include "gpu_test.h"
#include "model/drawn_positions.h"

namespace lucent::test {
namespace {

using nlohmann::json;

// A square pyramid, apex up: five positions, five normals (out from its centre) and 18
// indices, as the binary chunk holds them.
std::vector<uint8_t> pyramidBuffer() {
  const float positions[15] = {-0.5f, 0, -0.5f, 0.5f, 0, -0.5f, 0.5f, 0, 0.5f, -0.5f, 0, 0.5f, 0.1f, 1.2f, 0.2f};
  float normals[15];
  for (int v = 0; v < 5; ++v) {
    const glm::vec3 n = glm::normalize(glm::vec3(positions[3 * v], positions[3 * v + 1] - 0.3f, positions[3 * v + 2]));
    std::memcpy(normals + 3 * v, &n, sizeof n);
  }
  const uint16_t indices[18] = {0, 1, 2, 0, 2, 3, 0, 4, 1, 1, 4, 2, 2, 4, 3, 3, 4, 0};
  std::vector<uint8_t> bin(sizeof positions + sizeof normals + sizeof indices);
  std::memcpy(bin.data(), positions, sizeof positions);
  std::memcpy(bin.data() + sizeof positions, normals, sizeof normals);
  std::memcpy(bin.data() + sizeof positions + sizeof normals, indices, sizeof indices);
  return bin;
}

// Where the pyramids stand: at rest; turned; mirrored in x; turned and squashed unevenly.
const json kPlacements[] = {
    {{"translation", {-3, 0, 0}}},
    {{"translation", {-1, 0, 0}}, {"rotation", {0, 0.3826834, 0, 0.9238795}}},
    {{"translation", {1, 0, 0}}, {"scale", {-1, 1, 1}}},
    {{"translation", {3, 0, 0}}, {"rotation", {0.2588190, 0, 0, 0.9659258}}, {"scale", {1.5, 0.5, 1}}},
};

// Two pyramids at each placement, one flat-shaded (no NORMAL) and one with normals, a row
// above. Shared: one mesh of each kind that every node names. Otherwise: each node's mesh
// reads accessors of its own (over the same bytes), so that the loader places each copy.
std::vector<uint8_t> pyramidsGlb(bool shared) {
  json accessors = json::array(), meshes = json::array(), nodes = json::array(), roots = json::array();
  auto mesh = [&](bool withNormals) {
    const int first = static_cast<int>(accessors.size());
    accessors.push_back(
        {{"bufferView", 0}, {"componentType", 5126}, {"count", 5}, {"type", "VEC3"}, {"min", {-0.5, 0, -0.5}}, {"max", {0.5, 1.2, 0.5}}});
    accessors.push_back({{"bufferView", 1}, {"componentType", 5126}, {"count", 5}, {"type", "VEC3"}});
    accessors.push_back({{"bufferView", 2}, {"componentType", 5123}, {"count", 18}, {"type", "SCALAR"}});
    json attributes = {{"POSITION", first}};
    if (withNormals) attributes["NORMAL"] = first + 1;
    meshes.push_back({{"primitives", {{{"attributes", attributes}, {"indices", first + 2}}}}});
    return static_cast<int>(meshes.size()) - 1;
  };
  const int flat = mesh(false), smooth = mesh(true);
  for (const json& placement : kPlacements)
    for (const bool withNormals : {false, true}) {
      json node = placement;
      node["mesh"] = shared ? (withNormals ? smooth : flat) : mesh(withNormals);
      if (withNormals) node["translation"][1] = 2;
      roots.push_back(nodes.size());
      nodes.push_back(node);
    }
  const std::vector<uint8_t> bin = pyramidBuffer();
  const json gltf = {{"asset", {{"version", "2.0"}}},
                     {"buffers", {{{"byteLength", bin.size()}}}},
                     {"bufferViews",
                      {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 60}},
                       {{"buffer", 0}, {"byteOffset", 60}, {"byteLength", 60}},
                       {{"buffer", 0}, {"byteOffset", 120}, {"byteLength", 36}}}},
                     {"accessors", accessors},
                     {"meshes", meshes},
                     {"nodes", nodes},
                     {"scenes", {{{"nodes", roots}}}},
                     {"scene", 0}};
  return assembleGlb(gltf.dump(), bin);
}

std::shared_ptr<const Model> load(const std::vector<uint8_t>& glb) {
  Warnings w;
  return loadModel(glb, "pyramids.glb", DirectoryResolver(""), w);
}

TEST(Instancing, AGeometryPlacedManyTimesIsStoredOnce) {
  const auto shared = load(pyramidsGlb(true)), copied = load(pyramidsGlb(false));
  EXPECT_EQ(shared->triangleCount(), copied->triangleCount());
  EXPECT_EQ(shared->triangleCount(), 8u * 6u);
  // The flat pyramid's 18 vertices (three a triangle) and the smooth one's 5, once; the
  // copies, eight times. The mirrored placement draws a second index range, wound the other way.
  EXPECT_EQ(shared->vertices.size(), 18u + 5u);
  EXPECT_EQ(copied->vertices.size(), 4u * (18u + 5u));
  EXPECT_EQ(shared->instances.size(), 1u + 8u);
  EXPECT_EQ(copied->instances.size(), 1u);
  size_t mirrored = 0;
  EXPECT_EQ(shared->primitives.size(), 4u) << "each pyramid drawn at its unmirrored and at its mirrored placements";
  for (const Primitive& p : shared->primitives) {
    for (uint32_t k = p.firstInstance; k < p.firstInstance + p.instanceCount; ++k) mirrored += shared->instances[k].handedness < 0;
  }
  EXPECT_EQ(mirrored, 2u);
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_NEAR(shared->bounds.min[axis], copied->bounds.min[axis], 1e-6);
    EXPECT_NEAR(shared->bounds.max[axis], copied->bounds.max[axis], 1e-6);
  }
  EXPECT_NEAR(shared->bounds.radius, copied->bounds.radius, 1e-6);
}

// EXT_mesh_gpu_instancing: SimpleInstancing's one cube, [0, 1]^3, drawn at each of its 125
// instances (its README): the first the cube itself, the last translated by (10, 10, 10),
// rotated 90 degrees about (1, 1, 1) and scaled by 2, which leaves its corner (1, 1, 1) on the
// axis, at (12, 12, 12).
TEST(Instancing, EveryGpuInstanceIsDrawnFromOneCopyOfItsMesh) {
  Warnings w;
  const auto model = loadModelFile(assetsDir() + "/SimpleInstancing/SimpleInstancing.glb", w);
  EXPECT_TRUE(w.lines.empty()) << w.lines.front();
  EXPECT_EQ(model->triangleCount(), 125u * 12u);
  ASSERT_EQ(model->primitives.size(), 1u);
  EXPECT_EQ(model->primitives[0].instanceCount, 125u);
  EXPECT_EQ(model->indices.size(), 36u);  // one cube's
  std::vector<glm::dvec3> placed;
  DrawnPositions(*model).forEach([&](glm::dvec3 p) { placed.push_back(p); });
  for (glm::dvec3 corner : {glm::dvec3(0), glm::dvec3(1), glm::dvec3(10), glm::dvec3(12)})
    EXPECT_TRUE(std::any_of(placed.begin(), placed.end(), [&](glm::dvec3 p) { return glm::distance(p, corner) < 1e-4; })) << corner.x;
}

TEST(Instancing, MeshesNamingTheSameAccessorsShareOneGeometry) {
  Warnings w;
  const auto model = loadModelFile(assetsDir() + "/MetalRoughSpheresNoTextures/MetalRoughSpheresNoTextures.glb", w);
  // 98 of its meshes name one sphere's accessors, each with a material of its own.
  size_t spheres = 0;
  for (const Primitive& p : model->primitives) spheres += p.firstVertex == model->primitives[0].firstVertex;
  EXPECT_EQ(spheres, 98u);
  EXPECT_LT(model->vertices.size() * sizeof(Vertex), 8u << 20) << "the sphere's vertices once, not once a node";
  EXPECT_GT(model->triangleCount(), 1000000u);
}

class InstancedImage : public GpuTest {};

// Drawn instanced, the pyramids are the image their copies give within one 8-bit step but
// at a few edge pixels, where a transform rounded in single precision (the instance's) rather
// than double (the loader's) moves a silhouette by a fraction of a pixel.
TEST_F(InstancedImage, IsTheImageOfTheCopies) {
  const std::string scene = R"({"model": {"uri": "m"}, "camera": {"frame": {"azimuth": 20, "elevation": 15}},
    "materials": [{"match": "*", "baseColorFactor": [0.8, 0.5, 0.3, 1], "roughnessFactor": 0.5}],
    "output": {"width": 240, "height": 120, "antialias": "none"}})";
  const RenderedFrame shared = render(load(pyramidsGlb(true)), scene), copied = render(load(pyramidsGlb(false)), scene);
  ASSERT_EQ(shared.rgba.size(), copied.rgba.size());
  size_t differing = 0, covered = 0;
  for (size_t p = 0; p < shared.rgba.size() / 4; ++p) {
    covered += copied.rgba[4 * p + 3] > 0;
    for (int c = 0; c < 4; ++c)
      if (std::abs(shared.rgba[4 * p + c] - copied.rgba[4 * p + c]) > 1.0f / 255) {
        ++differing;
        break;
      }
  }
  EXPECT_GT(covered, shared.rgba.size() / 4 / 10) << "the pyramids cover a tenth of the image";
  EXPECT_LE(differing, covered / 200) << differing << " of " << covered << " covered pixels differ by more than a step";
}

}  // namespace
}  // namespace lucent::test
