#pragma once
// The environment's diffuse term (shading.md I1) as nine spherical-harmonic coefficients
// (Ramamoorthi & Hanrahan 2001, "An Efficient Representation for Irradiance Environment
// Maps"): the radiance L(w) projected on the real SH basis up to order 2,
//   L_k = sum over texels of L_texel x (the integral of Y_k over the texel),
// and each convolved with the clamped cosine, A_0 = pi, A_1 = 2 pi / 3, A_2 = pi / 4. What is
// kept is E(n) / pi = sum_k (A_l(k) / pi) L_k Y_k(n), the radiance a white Lambertian surface
// of normal n reflects: under a uniform environment of radiance L it is exactly L.
#include <array>

#include <glm/glm.hpp>

#include "environment/equirect_image.h"

namespace lucent {

struct IrradianceSh {
  std::array<glm::dvec3, 9> coefficients{};  // of E(n) / pi, for shBasis's Y_0..Y_8
};

// Y_0..Y_8 at the unit vector n: 1/(2 sqrt pi); sqrt(3/(4 pi)) (y, z, x); sqrt(15/(4 pi)) (xy, yz),
// sqrt(5/(16 pi)) (3 z^2 - 1), sqrt(15/(4 pi)) xz, sqrt(15/(16 pi)) (x^2 - y^2).
std::array<double, 9> shBasis(const glm::dvec3& n);

IrradianceSh projectIrradiance(const EquirectImage& radiance);

// E(n) / pi, clamped at 0 (order 2 rings below zero opposite a small bright source).
glm::dvec3 reflectedIrradiance(const IrradianceSh& sh, const glm::dvec3& n);

}  // namespace lucent
