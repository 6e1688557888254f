#include "environment/irradiance_sh.h"

#include <cmath>
#include <numbers>
#include <vector>

namespace lucent {
namespace {
// A_l / pi for the band of each coefficient.
constexpr std::array<double, 9> kCosineLobe = {1, 2.0 / 3, 2.0 / 3, 2.0 / 3, 0.25, 0.25, 0.25, 0.25, 0.25};
// The basis's normalisations (irradiance_sh.h).
const double kC0 = 0.5 / std::sqrt(std::numbers::pi), kC1 = std::sqrt(3 / (4 * std::numbers::pi)),
             kC2 = std::sqrt(15 / (4 * std::numbers::pi)), kC3 = std::sqrt(5 / (16 * std::numbers::pi)),
             kC4 = std::sqrt(15 / (16 * std::numbers::pi));
}  // namespace

std::array<double, 9> shBasis(const glm::dvec3& n) {
  return {kC0,
          kC1 * n.y,
          kC1 * n.z,
          kC1 * n.x,
          kC2 * n.x * n.y,
          kC2 * n.y * n.z,
          kC3 * (3 * n.z * n.z - 1),
          kC2 * n.x * n.z,
          kC4 * (n.x * n.x - n.y * n.y)};
}

namespace {

// The integrals over one row of texels (theta from a to b, with the measure's sin theta) and
// over one column (phi from a to b) of the factors the basis functions are made of: each
// function's integral over a texel is a sum of row factor x column factor, so the projection is
// exact for a map of constant texels (a uniform environment gives L_0 alone, to rounding).
struct RowIntegrals {
  double sin1, sinCos, sin2, sin2Cos, sin3, cos2Sin;
};
RowIntegrals rowIntegrals(double a, double b) {
  auto at = [](double t) {
    const double s = std::sin(t), c = std::cos(t);
    return RowIntegrals{-c, s * s / 2, t / 2 - std::sin(2 * t) / 4, s * s * s / 3, -c + c * c * c / 3, -c * c * c / 3};
  };
  const RowIntegrals A = at(a), B = at(b);
  return {B.sin1 - A.sin1, B.sinCos - A.sinCos, B.sin2 - A.sin2, B.sin2Cos - A.sin2Cos, B.sin3 - A.sin3, B.cos2Sin - A.cos2Sin};
}
struct ColumnIntegrals {
  double one, sin, cos, cos2, sin2, sinCos;
};
ColumnIntegrals columnIntegrals(double a, double b) {
  auto at = [](double p) {
    const double s = std::sin(p), c = std::cos(p);
    return ColumnIntegrals{p, -c, s, p / 2 + std::sin(2 * p) / 4, p / 2 - std::sin(2 * p) / 4, s * s / 2};
  };
  const ColumnIntegrals A = at(a), B = at(b);
  return {B.one - A.one, B.sin - A.sin, B.cos - A.cos, B.cos2 - A.cos2, B.sin2 - A.sin2, B.sinCos - A.sinCos};
}

// The integral of each Y_k over a texel, with (x, y, z) = (sin t sin p, cos t, -sin t cos p).
std::array<double, 9> texelBasisIntegrals(const RowIntegrals& r, const ColumnIntegrals& c) {
  return {kC0 * r.sin1 * c.one,
          kC1 * r.sinCos * c.one,
          -kC1 * r.sin2 * c.cos,
          kC1 * r.sin2 * c.sin,
          kC2 * r.sin2Cos * c.sin,
          -kC2 * r.sin2Cos * c.cos,
          kC3 * (3 * r.sin3 * c.cos2 - r.sin1 * c.one),
          -kC2 * r.sin3 * c.sinCos,
          kC4 * (r.sin3 * c.sin2 - r.cos2Sin * c.one)};
}

}  // namespace

IrradianceSh projectIrradiance(const EquirectImage& radiance) {
  std::vector<ColumnIntegrals> columns;
  for (int x = 0; x < radiance.width; ++x)
    columns.push_back(columnIntegrals(2 * std::numbers::pi * (double(x) / radiance.width - 0.5),
                                      2 * std::numbers::pi * (double(x + 1) / radiance.width - 0.5)));
  IrradianceSh sh;
  for (int y = 0; y < radiance.height; ++y) {
    const RowIntegrals row = rowIntegrals(std::numbers::pi * y / radiance.height, std::numbers::pi * (y + 1) / radiance.height);
    for (int x = 0; x < radiance.width; ++x) {
      const std::array<double, 9> Y = texelBasisIntegrals(row, columns[x]);
      const glm::dvec3 L(radiance.at(x, y));
      for (int k = 0; k < 9; ++k) sh.coefficients[k] += L * Y[k];
    }
  }
  for (int k = 0; k < 9; ++k) sh.coefficients[k] *= kCosineLobe[k];
  return sh;
}

glm::dvec3 reflectedIrradiance(const IrradianceSh& sh, const glm::dvec3& n) {
  const std::array<double, 9> Y = shBasis(n);
  glm::dvec3 e(0);
  for (int k = 0; k < 9; ++k) e += sh.coefficients[k] * Y[k];
  return glm::max(e, glm::dvec3(0));
}

}  // namespace lucent
