#include "shapes.h"

#include <cmath>
#include <numbers>

namespace lucent::bake::test {
namespace {

void addGrid(Mesh& m, int n, auto&& vertex) {
  const uint32_t base = static_cast<uint32_t>(m.positions.size());
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) vertex(i, j);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const uint32_t a = base + i * (n + 1) + j, b = a + 1, c = a + (n + 1), d = c + 1;
      m.indices.insert(m.indices.end(), {a, c, b, b, c, d});
    }
  }
}

void finish(Mesh& m) { m.primitives = {{0, static_cast<uint32_t>(m.indices.size()), 0, true}}; }

Mesh sphere(double radius, int segments, int rings, glm::dvec3 centre, bool mirrored) {
  Mesh m;
  const double pi = std::numbers::pi;
  for (int i = 0; i <= rings; ++i) {
    for (int j = 0; j <= segments; ++j) {
      // The seam column repeats column 0 exactly, and the poles are single points.
      const double theta = pi * i / rings, phi = 2 * pi * (j % segments) / segments;
      const double s = (i == 0 || i == rings) ? 0.0 : std::sin(theta);
      const double c = i == 0 ? 1.0 : i == rings ? -1.0 : std::cos(theta);
      const glm::dvec3 n(s * std::cos(phi), c, s * std::sin(phi));
      m.positions.emplace_back(centre + radius * n);
      m.normals.emplace_back(n);
      const double u = double(j) / segments;
      m.uvs.emplace_back(mirrored ? 1.0 - std::abs(2.0 * u - 1.0) : u, double(i) / rings);
    }
  }
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      const uint32_t a = i * (segments + 1) + j, b = a + 1, c = a + (segments + 1), d = c + 1;
      m.indices.insert(m.indices.end(), {a, b, c, b, d, c});
    }
  }
  finish(m);
  return m;
}

}  // namespace

Mesh uvSphere(double radius, int segments, int rings, glm::dvec3 centre) { return sphere(radius, segments, rings, centre, false); }

Mesh mirroredUvSphere(double radius) { return sphere(radius, 128, 64, glm::dvec3(0), true); }

Mesh box(glm::dvec3 half, int n) {
  Mesh m;
  // Coordinates from integer grid positions, so that edges shared by two faces agree to the bit.
  auto coord = [&](int k, double h) { return h * (2.0 * k / n - 1.0); };
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      const int face = axis * 2 + side;
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      glm::dvec3 normal(0);
      normal[axis] = side ? 1 : -1;
      const glm::dvec2 cell((face % 3) / 3.0, (face / 3) / 2.0);
      const uint32_t base = static_cast<uint32_t>(m.indices.size());
      addGrid(m, n, [&](int i, int j) {
        glm::dvec3 p;
        p[axis] = side ? half[axis] : -half[axis];
        p[u] = coord(i, half[u]);
        p[v] = coord(j, half[v]);
        m.positions.emplace_back(p);
        m.normals.emplace_back(normal);
        m.uvs.emplace_back(cell + glm::dvec2(0.02 + 0.29 * i / n, 0.02 + 0.46 * j / n));
      });
      // Outward winding: flip the grid's triangles on the faces where u x v points inward.
      if (side == 0)
        for (size_t t = base; t < m.indices.size(); t += 3) std::swap(m.indices[t + 1], m.indices[t + 2]);
    }
  }
  finish(m);
  return m;
}

Mesh sheet(double half, int n) {
  Mesh m;
  addGrid(m, n, [&](int i, int j) {
    m.positions.emplace_back(half * (2.0 * j / n - 1.0), 0.0, half * (2.0 * i / n - 1.0));
    m.normals.emplace_back(0, 1, 0);
    m.uvs.emplace_back(double(j) / n, double(i) / n);
  });
  finish(m);
  return m;
}

}  // namespace lucent::bake::test
