// The bake mesh of an instanced model (thickness_bakes.h): every placement of a geometry in
// world space, the geometry's own vertices at its first; a vertex-mode bake read back into
// Model::vertices from that first placement.
#include <gtest/gtest.h>

#include "pipeline/thickness_bakes.h"

namespace lucent {
namespace {

// One triangle's geometry drawn by two primitives of two materials: the first at the identity
// and at x + 10, the second at z + 5.
Model twiceDrawnTriangle() {
  Model m;
  for (const glm::vec3 p : {glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)}) {
    Vertex v{};
    v.position = p;
    v.normal = {0, 0, 1};
    m.vertices.push_back(v);
  }
  m.indices = {0, 1, 2};
  m.materials = {Material{"a"}, Material{"b"}};
  Instance moved;
  moved.world[3] = glm::vec4(10, 0, 0, 1);
  Instance raised;
  raised.world[3] = glm::vec4(0, 0, 5, 1);
  m.instances = {Instance{}, Instance{}, moved, raised};
  Primitive a;
  a.indexCount = 3;
  a.vertexCount = 3;
  a.firstInstance = 1;
  a.instanceCount = 2;
  Primitive b = a;
  b.material = 1;
  b.firstInstance = 3;
  b.instanceCount = 1;
  m.primitives = {a, b};
  return m;
}

TEST(BakeGeometry, HoldsEveryPlacementInWorldSpace) {
  const Model m = twiceDrawnTriangle();
  const BakeGeometry g = bakeGeometryOf(m);
  ASSERT_EQ(g.mesh.positions.size(), 9u);  // the geometry's own three, then two copies
  EXPECT_EQ(g.mesh.positions[0], glm::vec3(0, 0, 0));
  EXPECT_EQ(g.mesh.positions[4], glm::vec3(11, 0, 0));
  EXPECT_EQ(g.mesh.positions[8], glm::vec3(0, 1, 5));
  EXPECT_EQ(g.mesh.indices, (std::vector<uint32_t>{0, 1, 2, 3, 4, 5, 6, 7, 8}));
  ASSERT_EQ(g.mesh.primitives.size(), 3u);
  EXPECT_EQ(g.mesh.primitives[2].material, 1);
  EXPECT_EQ(g.firstPlaced, (std::vector<uint32_t>{0, 6}));
}

TEST(BakeGeometry, AVertexBakeTakesTheMaterialsFirstPlacement) {
  const Model m = twiceDrawnTriangle();
  const BakeGeometry g = bakeGeometryOf(m);
  bake::BakeResult r;
  r.mode = bake::Mode::Vertex;
  r.vertexValues = {0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f, 0.7f, 0.8f, 0.9f};
  EXPECT_EQ(modelVertexValues(m, g, r, 0), (std::vector<float>{0.1f, 0.2f, 0.3f}));
  EXPECT_EQ(modelVertexValues(m, g, r, 1), (std::vector<float>{0.7f, 0.8f, 0.9f}));
}

TEST(BakeGeometry, OfAModelPlacedOnceIsItsVerticesAsLoaded) {
  Model m = twiceDrawnTriangle();
  m.primitives.resize(1);
  m.primitives[0].firstInstance = 0;
  m.primitives[0].instanceCount = 1;
  const BakeGeometry g = bakeGeometryOf(m);
  ASSERT_EQ(g.mesh.positions.size(), 3u);
  for (size_t v = 0; v < 3; ++v) EXPECT_EQ(g.mesh.positions[v], m.vertices[v].position);
  EXPECT_EQ(g.mesh.indices, m.indices);
}

// Two materials drawing one geometry (meshes that name the same accessors): a bake of the
// first must leave the second's vertices as they were.
TEST(BakeGeometry, AVertexBakeOfOneMaterialLeavesAnotherThatSharesItsVertices) {
  Model m = twiceDrawnTriangle();
  for (Vertex& v : m.vertices) v.thickness = glm::vec3(1);
  m.vertexSource = {0, 1, 2};
  MaterialBake b;
  b.material = 0;
  b.result.mode = bake::Mode::Vertex;
  b.result.vertexValues = {0.2f, 0.3f, 0.4f};
  attachVertexValues(m, b);
  const Primitive &a = m.primitives[0], &other = m.primitives[1];
  EXPECT_TRUE(a.hasThickness);
  EXPECT_FALSE(other.hasThickness);
  ASSERT_EQ(m.vertices.size(), 6u) << "the baked material's own copy of the shared vertices";
  EXPECT_EQ(a.firstVertex, 3u);
  for (uint32_t i = 0; i < 3; ++i) {
    EXPECT_EQ(m.vertices[m.indices[a.firstIndex + i]].thickness, glm::vec3(0.2f + 0.1f * i));
    EXPECT_EQ(m.vertices[m.indices[other.firstIndex + i]].thickness, glm::vec3(1));
    EXPECT_EQ(m.vertexSource[m.indices[a.firstIndex + i]], i);
  }
}

// Both materials baked per vertex onto one model copy, as ThicknessBakes attaches a scene's bakes:
// the second's values are by the loaded model's vertices, though the first added copies.
TEST(BakeGeometry, EachMaterialOfASharedGeometryKeepsItsOwnVertexBake) {
  Model m = twiceDrawnTriangle();
  m.vertexSource = {0, 1, 2};
  for (int material : {0, 1}) {
    MaterialBake b;
    b.material = material;
    b.result.mode = bake::Mode::Vertex;
    b.result.vertexValues = {0.1f + material, 0.2f + material, 0.3f + material};
    attachVertexValues(m, b);
  }
  for (int material : {0, 1}) {
    const Primitive& p = m.primitives[material];
    EXPECT_TRUE(p.hasThickness);
    for (uint32_t i = 0; i < 3; ++i) EXPECT_EQ(m.vertices[m.indices[p.firstIndex + i]].thickness, glm::vec3(0.1f * (i + 1) + material));
  }
}

}  // namespace
}  // namespace lucent
