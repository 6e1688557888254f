#pragma once
// The reference's visibility (shading.md S1), from the geometry rather than a shadow map: a
// ray cast in double precision against the model's triangles, through a bounding volume
// hierarchy (median splits, eight triangles a leaf) so that a 144k-triangle model answers a
// frame's rays in a second.
#include <vector>

#include <glm/glm.hpp>

#include "model/model.h"
#include "scene/resolved_scene.h"

namespace lucent::reference {

class Occluders {
 public:
  // The triangles of the primitives that `casts` marks (by primitive; empty: all of them).
  explicit Occluders(const Model& model, const std::vector<bool>& casts = {});

  // Whether the segment origin + t x direction, t in (tMin, tMax), meets a triangle.
  bool occluded(glm::dvec3 origin, glm::dvec3 direction, double tMin, double tMax) const;

  // V_k of light k at surface point p of normal N (S1, S3): 0 when a triangle lies between the
  // light and q = p + N x 1.5 texels (`texel`: the size of one of the light's shadow-map texels
  // at p), else 1; 1 for a light that casts no shadow. A directional light is infinitely far.
  double visibility(const Light& light, glm::dvec3 p, glm::dvec3 N, double texel) const;

 private:
  struct Triangle {
    glm::dvec3 a, b, c;
  };
  struct Node {
    glm::dvec3 lo, hi;
    int first = 0, count = 0;  // a leaf: triangles [first, first + count)
    int left = -1, right = -1;
  };
  int build(int first, int count);
  bool hits(const Triangle& t, glm::dvec3 o, glm::dvec3 d, double tMin, double tMax) const;

  std::vector<Triangle> triangles_;
  std::vector<Node> nodes_;
};

}  // namespace lucent::reference
