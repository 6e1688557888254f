#pragma once
// The finest mip level a frame can sample of a texture (architecture.md, "Texture levels"): the
// levels finer than it are built on the CPU but never uploaded.
//
// The bound, for a surface that samples a texture of W x H texels through the linear part T of
// its KHR_texture_transform:
// - s, the UV spread: the largest singular value of the map from the surface (unit length in its
//   vertices' frame) to UV, taken as its least over a run of triangles (uvClustersOf).
// - P, the most pixels a unit length can span in the view over the run's box (pixelDensity).
// - A pixel step then spans at least 1/P of the surface in every direction, and the texel
//   coordinates' screen Jacobian has a largest singular value of at least sigma_min(D T) s / P,
//   D = diag(W, H).
// - Vulkan's scale factor rho may be approximated down to the largest component of each
//   derivative (Vulkan 1.3, "Scale Factor Operation"), at least half that value, and the
//   trilinear filter reads levels floor(lambda) and up, lambda = log2 rho.
// - Half a level more is kept, for the LOD's precision and for the derivatives of a 2x2 quad,
//   whose helper lanes reach a pixel past a triangle's edge: the finest level is
//   max(0, floor(log2(sigma_min(D T) s / (2 sqrt(2) P)))), the least over the runs.
// A triangle whose UVs are one point has s = 0 and samples level 0, as do points and lines (their
// UV does not change across a pixel) and a surface that reaches a view's eye plane (P unbounded).
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include <glm/glm.hpp>

#include "model/model.h"

namespace lucent {

// What a view resolves: world to clip space, and its pixels (the internal size; a shadow
// map's texels).
struct SamplingView {
  glm::dmat4 viewProjection{1.0};
  double width = 0, height = 0;
};

// The view-independent part of a primitive's bound, a run of consecutive triangles at a time
// (index order keeps neighbours together, so that one far-off triangle with a tight UV map
// does not set the bound of the whole primitive): the box of their vertices, in their frame (its
// instances place it), and their least UV spread s by UV set (TEXCOORD_0 and _1). A triangle of
// zero area draws no pixel and is left out, as is a run without another.
struct UvCluster {
  glm::dvec3 lo{0}, hi{0};
  std::array<double, 2> least{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
};
inline constexpr uint32_t kTrianglesPerUvCluster = 64;
std::vector<UvCluster> uvClustersOf(const Model& model, const Primitive& primitive);

// How densely a view's pixels cover a frame that `place` puts in the world: at most
// `numerator / w` pixels a unit length at a point of clip w, w = dot(wRow, p) + w0.
struct PixelDensity {
  double numerator = 0;
  glm::dvec3 wRow{0};
  double w0 = 1;
  // The most pixels a unit length spans within the box [lo, hi]: infinity where the box reaches
  // the view's eye plane, 0 for an empty box.
  double mostWithin(glm::dvec3 lo, glm::dvec3 hi) const;
};
PixelDensity pixelDensity(const SamplingView& view, const glm::dmat4& place);

// The finest level of a width x height texture, through KHR_texture_transform's `uvTransform`,
// that surfaces whose UV changes by at least `uvPerPixel` from one pixel to the next can sample,
// and no finer than the last level whose sides are exactly the image's halved (an image
// uploaded from there samples as the whole chain does). 0 for a uvPerPixel of 0.
uint32_t finestMipLevel(double uvPerPixel, const glm::mat3& uvTransform, uint32_t width, uint32_t height);

}  // namespace lucent
