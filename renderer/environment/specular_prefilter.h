#pragma once
// The environment's specular term (shading.md I2) reads the radiance prefiltered by the GGX
// lobe, with the split-sum assumption N = V = R (Karis 2013):
//   P(R, roughness) = integral of L(l) D(h) N.l dl / integral of D(h) N.l dl,  N = V = R,
// one equirectangular level per roughness, level i of n at roughness i / (n - 1), each half
// the size of the one before (a rougher lobe needs fewer texels). Each texel is estimated with
// GGX-distributed samples that read a box-filtered chain of the source at the level whose texel
// covers the sample's solid angle (filtered importance sampling, Krivanek & Colbert 2008), so
// a few dozen samples give a smooth result (bench/environment_bench: the time; the error, against
// a quadrature, in tests/renderer/environment_test.cpp).
#include <vector>

#include "environment/equirect_image.h"

namespace lucent {

struct PrefilterSettings {
  int width = 256;   // of level 0; its height is half
  int levels = 6;    // roughness 0, 0.2, ..., 1
  int samples = 32;  // of level 1, doubled at each level after it: a rougher level has a wider
                     // lobe and a quarter of the texels, so each level costs about half the one before
};

struct PrefilteredSpecular {
  std::vector<EquirectImage> levels;
};

PrefilteredSpecular prefilterSpecular(const EquirectImage& radiance, const PrefilterSettings& settings = {});

// The box-filtered chain of `image` down to a 4 x 2 level; and a trilinear read of it at `lod`.
std::vector<EquirectImage> boxChain(const EquirectImage& image);
glm::vec3 sampleChain(const std::vector<EquirectImage>& chain, const glm::dvec3& direction, double lod);

}  // namespace lucent
