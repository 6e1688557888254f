#include "environment/irradiance_sh.h"

#include <cmath>

namespace lucent {
namespace {
constexpr double kPi = 3.14159265358979323846;
// A_l / pi for the band of each coefficient.
constexpr std::array<double, 9> kCosineLobe = {1, 2.0 / 3, 2.0 / 3, 2.0 / 3, 0.25, 0.25, 0.25, 0.25, 0.25};
}  // namespace

std::array<double, 9> shBasis(const glm::dvec3& n) {
  const double c0 = 0.5 / std::sqrt(kPi), c1 = std::sqrt(3 / (4 * kPi)), c2 = std::sqrt(15 / (4 * kPi));
  const double c3 = std::sqrt(5 / (16 * kPi)), c4 = std::sqrt(15 / (16 * kPi));
  return {c0,
          c1 * n.y,
          c1 * n.z,
          c1 * n.x,
          c2 * n.x * n.y,
          c2 * n.y * n.z,
          c3 * (3 * n.z * n.z - 1),
          c2 * n.x * n.z,
          c4 * (n.x * n.x - n.y * n.y)};
}

IrradianceSh projectIrradiance(const EquirectImage& radiance) {
  IrradianceSh sh;
  for (int y = 0; y < radiance.height; ++y) {
    const double dOmega = texelSolidAngle(radiance, y);
    for (int x = 0; x < radiance.width; ++x) {
      const std::array<double, 9> Y = shBasis(texelDirection(radiance, x, y));
      const glm::dvec3 L(radiance.at(x, y));
      for (int k = 0; k < 9; ++k) sh.coefficients[k] += L * (Y[k] * dOmega);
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
