#include "gpu/finest_mip_level.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>
#include <optional>

namespace lucent {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The singular values of a 2x2 matrix, largest first: the largest from its Frobenius norm and
// determinant, sigma^2 = (F^2 + sqrt(F^4 - 4 det^2)) / 2, the smallest as |det| / sigma_max (the
// difference of the two roots cancels where their ratio is large).
std::pair<double, double> singularValues(const glm::dmat2& a) {
  const double f2 = a[0][0] * a[0][0] + a[0][1] * a[0][1] + a[1][0] * a[1][0] + a[1][1] * a[1][1];
  const double det = glm::determinant(a);
  const double largest = std::sqrt((f2 + std::sqrt(std::max(0.0, f2 * f2 - 4 * det * det))) / 2);
  return {largest, largest > 0 ? std::abs(det) / largest : 0.0};
}

// The largest singular value of the 2x3 matrix with rows a and b: the root of the largest
// eigenvalue of [a.a a.b; a.b b.b].
double largestSingularValue(const glm::dvec3& a, const glm::dvec3& b) {
  const double aa = glm::dot(a, a), bb = glm::dot(b, b), ab = glm::dot(a, b);
  return std::sqrt((aa + bb) / 2 + std::sqrt((aa - bb) * (aa - bb) / 4 + ab * ab));
}

// The largest singular value of the map from a triangle's plane to its UVs; nothing for a
// triangle of zero area, 0 where it is not finite (the bound falls to level 0). The plane's
// frame: x along e1, y the rest of e2.
std::optional<double> spreadOf(glm::dvec3 e1, glm::dvec3 e2, glm::dvec2 d1, glm::dvec2 d2) {
  const double l1 = glm::length(e1);
  if (!(l1 > 0)) return std::nullopt;
  const glm::dvec3 x = e1 / l1;
  const double e2x = glm::dot(e2, x);
  const double e2y = glm::length(e2 - e2x * x);
  if (!(e2y > 0)) return std::nullopt;
  const glm::dmat2 plane(l1, 0, e2x, e2y);  // columns: e1 and e2 in the plane's frame
  const glm::dmat2 uv(d1, d2);
  const double s = singularValues(uv * glm::inverse(plane)).first;
  return std::isfinite(s) ? s : 0.0;
}

}  // namespace

std::vector<UvCluster> uvClustersOf(const Model& model, const Primitive& primitive) {
  std::vector<UvCluster> clusters;
  const uint32_t triangles = primitive.indexCount / 3;
  for (uint32_t first = 0; first < triangles; first += kTrianglesPerUvCluster) {
    UvCluster c;
    c.lo = glm::dvec3(kInfinity);
    c.hi = glm::dvec3(-kInfinity);
    bool drawn = false;
    for (uint32_t t = first; t < std::min(triangles, first + kTrianglesPerUvCluster); ++t) {
      const uint32_t* index = &model.indices[primitive.firstIndex + 3 * t];
      const Vertex &a = model.vertices[index[0]], &b = model.vertices[index[1]], &v = model.vertices[index[2]];
      const glm::dvec3 e1 = glm::dvec3(b.position) - glm::dvec3(a.position), e2 = glm::dvec3(v.position) - glm::dvec3(a.position);
      const std::array<std::optional<double>, 2> s{
          spreadOf(e1, e2, glm::dvec2(b.uv0) - glm::dvec2(a.uv0), glm::dvec2(v.uv0) - glm::dvec2(a.uv0)),
          spreadOf(e1, e2, glm::dvec2(b.uv1) - glm::dvec2(a.uv1), glm::dvec2(v.uv1) - glm::dvec2(a.uv1))};
      if (!s[0]) continue;  // both or neither: the area decides
      drawn = true;
      for (int set = 0; set < 2; ++set) c.least[set] = std::min(c.least[set], *s[set]);
      for (const Vertex* corner : {&a, &b, &v}) {
        c.lo = glm::min(c.lo, glm::dvec3(corner->position));
        c.hi = glm::max(c.hi, glm::dvec3(corner->position));
      }
    }
    if (drawn) clusters.push_back(c);
  }
  return clusters;
}

PixelDensity pixelDensity(const SamplingView& view, const glm::dmat4& place) {
  const glm::dmat4 m = view.viewProjection * place;
  auto row = [&](int r) { return glm::dvec3(m[0][r], m[1][r], m[2][r]); };
  const glm::dvec3 rx = row(0), ry = row(1), rw = row(3);
  // A pixel's x is (x_ndc + 1) W / 2 with x_ndc = clip x / w, so its gradient in the point is
  // (W / 2)(rx - x_ndc rw) / w, and y's likewise: a largest singular value convex in the
  // drawn pixel's (x_ndc, y_ndc), within [-1, 1]^2, so largest at a corner of the viewport.
  double most = 0;
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0})
      most = std::max(most, largestSingularValue(view.width / 2 * (rx - sx * rw), view.height / 2 * (ry - sy * rw)));
  return {most, rw, m[3][3]};
}

double PixelDensity::mostWithin(glm::dvec3 lo, glm::dvec3 hi) const {
  if (!(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z)) return 0;  // no vertex: nothing drawn
  // The clip w, affine in the point: least at a corner of the box.
  double leastW = kInfinity;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 p(corner & 1 ? hi.x : lo.x, corner & 2 ? hi.y : lo.y, corner & 4 ? hi.z : lo.z);
    leastW = std::min(leastW, glm::dot(wRow, p) + w0);
  }
  return leastW > 0 ? numerator / leastW : kInfinity;
}

uint32_t finestMipLevel(double uvPerPixel, const glm::mat3& uvTransform, uint32_t width, uint32_t height) {
  const glm::dmat2 texels = glm::dmat2(width, 0, 0, height) * glm::dmat2(glm::dvec2(uvTransform[0]), glm::dvec2(uvTransform[1]));
  const double rho = singularValues(texels).second * uvPerPixel / (2 * std::numbers::sqrt2);  // the approximation's 2, half a level
  if (!(rho >= 1)) return 0;                                                                  // also NaN
  // No finer than the last level whose sides are the image's halved exactly: from it on, the
  // image's level k is the chain's level first + k, texel for texel, and lambda moves by first.
  const auto exact = static_cast<uint32_t>(std::min(std::countr_zero(width), std::countr_zero(height)));
  return std::min(exact, static_cast<uint32_t>(std::floor(std::log2(std::min(rho, 1e30)))));
}

}  // namespace lucent
