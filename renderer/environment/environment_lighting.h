#pragma once
// What the lighting pass needs of an environment (shading.md I1, I2), computed once per
// environment on the CPU: the diffuse term's nine SH coefficients and the specular term's
// prefiltered levels. The BRDF table they pair with is the same for every environment
// (brdf_lut.h).
#include "environment/equirect_image.h"
#include "environment/irradiance_sh.h"
#include "environment/specular_prefilter.h"

namespace lucent {

struct EnvironmentLighting {
  IrradianceSh irradiance;
  PrefilteredSpecular specular;
};

// The SH are projected from the source's box chain at 512 texels wide or less: order 2 sees
// nothing finer, and an 8k map would cost seconds.
EnvironmentLighting computeEnvironmentLighting(const EquirectImage& radiance);

}  // namespace lucent
