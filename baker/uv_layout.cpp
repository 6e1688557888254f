#include "uv_layout.h"

#include <algorithm>
#include <cmath>

namespace lucent::bake {
namespace {

double edge(glm::dvec2 a, glm::dvec2 b, glm::dvec2 p) { return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x); }

// The top-left rule: of two triangles sharing an edge, exactly one owns the texel centres
// on it, so a seam inside an island neither leaves a hole nor counts as an overlap.
bool ownsEdge(glm::dvec2 a, glm::dvec2 b) { return a.y < b.y || (a.y == b.y && a.x > b.x); }

bool inside(double w, bool owned) { return w > 0 || (w == 0 && owned); }

int wrap(int64_t i, int n) { return static_cast<int>(((i % n) + n) % n); }

float maxAbs(glm::vec3 v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }

class Rasterizer {
 public:
  Rasterizer(const Mesh& mesh, UvLayout& out) : mesh_(mesh), out_(out), res_(out.resolution) {}

  void triangle(uint32_t i0, uint32_t i1, uint32_t i2) {
    const glm::dvec3 p[3] = {mesh_.positions[i0], mesh_.positions[i1], mesh_.positions[i2]};
    const glm::dvec3 faceNormal = glm::cross(p[1] - p[0], p[2] - p[0]);
    const double faceLength = glm::length(faceNormal);
    if (!(faceLength > 0)) return;  // degenerate in space: nothing to bake; dilation fills around it
    glm::dvec2 uv[3] = {glm::dvec2(mesh_.uvs[i0]) * double(res_), glm::dvec2(mesh_.uvs[i1]) * double(res_),
                        glm::dvec2(mesh_.uvs[i2]) * double(res_)};
    const glm::vec3 n[3] = {mesh_.normals[i0], mesh_.normals[i1], mesh_.normals[i2]};
    uint32_t order[3] = {0, 1, 2};
    double area = edge(uv[0], uv[1], uv[2]);
    if (area == 0) return;  // zero-area in UV: covers no texel centre
    if (area < 0) {         // one orientation for the edge ownership rule
      std::swap(order[1], order[2]);
      area = -area;
    }
    const glm::dvec2 a = uv[order[0]], b = uv[order[1]], c = uv[order[2]];
    const glm::dvec2 lo = glm::min(a, glm::min(b, c)), hi = glm::max(a, glm::max(b, c));
    if (hi.x - lo.x > res_ || hi.y - lo.y > res_) {
      ++out_.oversizedTriangles;
      return;
    }
    const float magnitude = std::max({maxAbs(mesh_.positions[i0]), maxAbs(mesh_.positions[i1]), maxAbs(mesh_.positions[i2])});
    const bool own0 = ownsEdge(b, c), own1 = ownsEdge(c, a), own2 = ownsEdge(a, b);
    // Texel centres (x + 0.5, y + 0.5) inside the box.
    const int64_t x0 = static_cast<int64_t>(std::ceil(lo.x - 0.5)), x1 = static_cast<int64_t>(std::floor(hi.x - 0.5));
    const int64_t y0 = static_cast<int64_t>(std::ceil(lo.y - 0.5)), y1 = static_cast<int64_t>(std::floor(hi.y - 0.5));
    for (int64_t y = y0; y <= y1; ++y) {
      for (int64_t x = x0; x <= x1; ++x) {
        const glm::dvec2 q(x + 0.5, y + 0.5);
        const double w0 = edge(b, c, q), w1 = edge(c, a, q), w2 = edge(a, b, q);
        if (!inside(w0, own0) || !inside(w1, own1) || !inside(w2, own2)) continue;
        double bary[3];
        bary[order[0]] = w0 / area;
        bary[order[1]] = w1 / area;
        bary[order[2]] = w2 / area;
        cover(wrap(y, res_) * res_ + wrap(x, res_), p, n, bary, faceNormal / faceLength, magnitude);
      }
    }
  }

 private:
  void cover(int texel, const glm::dvec3 p[3], const glm::vec3 n[3], const double bary[3], glm::dvec3 faceNormal, float magnitude) {
    if (out_.texelPoint[texel] >= 0) {
      ++out_.overlappingTexels;
      return;
    }
    const glm::dvec3 position = bary[0] * p[0] + bary[1] * p[1] + bary[2] * p[2];
    glm::dvec3 normal = bary[0] * glm::dvec3(n[0]) + bary[1] * glm::dvec3(n[1]) + bary[2] * glm::dvec3(n[2]);
    const double length = glm::length(normal);
    normal = length > 1e-12 && std::isfinite(length) ? normal / length : faceNormal;
    out_.texelPoint[texel] = static_cast<int32_t>(out_.points.size());
    out_.points.push_back({glm::vec3(position), glm::vec3(normal), magnitude, static_cast<uint32_t>(texel)});
  }

  const Mesh& mesh_;
  UvLayout& out_;
  int res_;
};

}  // namespace

double uvCoverage(const Mesh& mesh, int material) {
  double area = 0;
  for (const MeshPrimitive& prim : mesh.primitives) {
    if (prim.material != material || !prim.hasUv) continue;
    for (uint32_t i = prim.firstIndex; i + 2 < prim.firstIndex + prim.indexCount; i += 3) {
      const glm::dvec2 a(mesh.uvs[mesh.indices[i]]), b(mesh.uvs[mesh.indices[i + 1]]), c(mesh.uvs[mesh.indices[i + 2]]);
      area += 0.5 * std::abs(edge(a, b, c));
    }
  }
  return std::min(area, 1.0);
}

UvLayout rasterizeUvLayout(const Mesh& mesh, int material, int resolution) {
  UvLayout layout;
  layout.resolution = resolution;
  layout.texelPoint.assign(static_cast<size_t>(resolution) * resolution, -1);
  Rasterizer raster(mesh, layout);
  for (const MeshPrimitive& prim : mesh.primitives) {
    if (prim.material != material || !prim.hasUv) continue;
    for (uint32_t i = prim.firstIndex; i + 2 < prim.firstIndex + prim.indexCount; i += 3)
      raster.triangle(mesh.indices[i], mesh.indices[i + 1], mesh.indices[i + 2]);
  }
  return layout;
}

}  // namespace lucent::bake
