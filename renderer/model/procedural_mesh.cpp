#include "model/procedural_mesh.h"

#include <cmath>
#include <numbers>

#include "model/drawn_positions.h"

namespace lucent {
namespace {

std::shared_ptr<Model> singleMaterial(std::vector<Vertex> vertices, std::vector<uint32_t> indices, bool thicknessAndColor) {
  auto m = std::make_shared<Model>();
  m->vertices = std::move(vertices);
  m->indices = std::move(indices);
  m->materials.push_back(Material{"default"});
  Primitive p;
  p.indexCount = static_cast<uint32_t>(m->indices.size());
  p.vertexCount = static_cast<uint32_t>(m->vertices.size());
  p.hasUv0 = true;
  p.hasThickness = p.hasColor = thicknessAndColor;
  m->primitives.push_back(p);
  updateBounds(*m);
  return m;
}

Vertex vertex(glm::dvec3 p, glm::dvec3 n, glm::dvec2 uv) {
  Vertex v{};
  v.position = glm::vec3(p);
  v.normal = glm::vec3(n);
  v.uv0 = glm::vec2(uv);
  v.color = glm::vec4(1);
  v.thickness = glm::vec3(1);
  return v;
}

// Indices of a (rows+1) x (cols+1) vertex grid, counter-clockwise seen from outside.
std::vector<uint32_t> gridIndices(int rows, int cols) {
  std::vector<uint32_t> idx;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const uint32_t a = r * (cols + 1) + c, b = a + 1, d = a + cols + 1, e = d + 1;
      idx.insert(idx.end(), {a, d, b, b, d, e});
    }
  return idx;
}

}  // namespace

std::shared_ptr<Model> sphereModel(glm::dvec3 center, double radius, int segments) {
  const int rows = segments / 2, cols = segments;
  std::vector<Vertex> v;
  for (int r = 0; r <= rows; ++r) {
    const double theta = std::numbers::pi * r / rows;  // from +Y down
    for (int c = 0; c <= cols; ++c) {
      const double phi = 2 * std::numbers::pi * c / cols;
      const glm::dvec3 n(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi));
      v.push_back(vertex(center + radius * n, n, {double(c) / cols, double(r) / rows}));
    }
  }
  return singleMaterial(std::move(v), gridIndices(rows, cols), false);
}

std::shared_ptr<Model> planeModel(glm::dvec3 center, glm::dvec3 normal, double size) {
  normal = glm::normalize(normal);
  const glm::dvec3 helper = std::abs(normal.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
  const glm::dvec3 u = glm::normalize(glm::cross(helper, normal)), w = glm::cross(normal, u);
  const int n = 8;
  std::vector<Vertex> v;
  for (int r = 0; r <= n; ++r)
    for (int c = 0; c <= n; ++c) {
      const double s = double(c) / n, t = double(r) / n;
      // Rows advance along -w so that grid order is counter-clockwise seen from +normal.
      v.push_back(vertex(center + (s - 0.5) * size * u - (t - 0.5) * size * w, normal, {s, t}));
    }
  return singleMaterial(std::move(v), gridIndices(n, n), false);
}

std::shared_ptr<Model> boxModel(glm::dvec3 center, glm::dvec3 half) {
  std::vector<std::shared_ptr<Model>> faces;
  for (int axis = 0; axis < 3; ++axis)
    for (const double side : {-1.0, 1.0}) {
      glm::dvec3 normal(0);
      normal[axis] = side;
      // A square face of side 2: scaled to the box's two other extents.
      auto face = planeModel(glm::dvec3(0), normal, 2.0);
      glm::dvec3 scale = half;
      for (Vertex& v : face->vertices) {
        glm::dvec3 p = glm::dvec3(v.position);
        p[axis] = side;
        v.position = glm::vec3(center + p * scale);
      }
      faces.push_back(face);
    }
  return mergedModel(faces);
}

std::shared_ptr<Model> mergedModel(const std::vector<std::shared_ptr<Model>>& parts) {
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;
  for (const auto& part : parts) {
    const auto base = static_cast<uint32_t>(vertices.size());
    vertices.insert(vertices.end(), part->vertices.begin(), part->vertices.end());
    for (uint32_t i : part->indices) indices.push_back(base + i);
  }
  auto merged = singleMaterial(std::move(vertices), std::move(indices), false);
  if (!parts.empty()) merged->materials = parts.front()->materials;
  return merged;
}

std::shared_ptr<Model> demoModel() {
  const int rings = 160, sides = 48;
  const double major = 1.0, r0 = 0.12;
  std::vector<Vertex> v;
  for (int i = 0; i <= rings; ++i) {
    const double u = 2 * std::numbers::pi * i / rings;
    const double tube = 0.08 + 0.22 * (0.5 + 0.5 * std::cos(3 * u));  // three swellings
    const glm::dvec3 c(major * std::cos(u), 0.15 * std::sin(3 * u), major * std::sin(u));
    const glm::dvec3 radial(std::cos(u), 0, std::sin(u));
    for (int j = 0; j <= sides; ++j) {
      const double a = 2 * std::numbers::pi * j / sides;
      const glm::dvec3 n = std::cos(a) * radial + std::sin(a) * glm::dvec3(0, 1, 0);
      Vertex vx = vertex(c + tube * n, n, {double(i) / rings, double(j) / sides});
      vx.thickness = glm::vec3(static_cast<float>(std::exp(-tube / r0)));
      vx.color = glm::vec4(1.0f, 0.55f, 0.42f, 1.0f);
      v.push_back(vx);
    }
  }
  // Grid order here runs clockwise seen from outside; swap to counter-clockwise.
  std::vector<uint32_t> idx = gridIndices(rings, sides);
  for (size_t t = 0; t < idx.size(); t += 3) std::swap(idx[t + 1], idx[t + 2]);
  auto m = singleMaterial(std::move(v), std::move(idx), true);
  m->materials[0].name = "skin";
  m->materials[0].roughnessFactor = 0.45f;
  m->materials[0].metallicFactor = 0.0f;
  return m;
}

}  // namespace lucent
