#pragma once
// A double-precision CPU implementation of spec/shading.md, term by term, written from the
// spec alone (not from the shaders). Fed the G-buffer AOVs of a GPU frame, it says what every
// pixel must hold.
#include <vector>

#include <glm/glm.hpp>

#include "environment/brdf_lut.h"
#include "environment/environment_lighting.h"
#include "scene/resolved_scene.h"

namespace lucent::reference {

struct SurfaceInputs {
  glm::dvec3 position, normal, baseColor, emission, thickness;  // thickness: t x tint (0 if opaque)
  double metallic = 0, roughness = 1, occlusion = 1;
  // The dielectric's (shading.md F1): KHR_materials_ior's, KHR_materials_specular's (factor x texture).
  double ior = 1.5, specular = 1;
  glm::dvec3 specularColor{1};
  // The clear coat's (C0): strength (0: none), roughness, and normal; zero: `normal`, which is
  // the interpolated normal C0 asks for where the surface has no normal map (every scene the
  // reference is given).
  double clearcoat = 0, clearcoatRoughness = 0;
  glm::dvec3 clearcoatNormal{0};
  // The sheen's (H0): colour (black: none) and roughness.
  glm::dvec3 sheenColor{0};
  double sheenRoughness = 0;
  // The thin film's (K0): strength (0: none), index, thickness in nm.
  double iridescence = 0, iridescenceIor = 1.3, iridescenceThickness = 400;
  // The anisotropy's (N0): strength (0: none) and rotation, and the mesh's tangent at the
  // surface (xyz, w its handedness), which the direction is turned from.
  double anisotropy = 0, anisotropyRotation = 0;
  glm::dvec4 tangent{0};
};

struct MaterialInputs {
  bool translucent = false;
  double power = 0, distortion = 0, ambient = 0, scale = 1;
  glm::dvec3 wrap{0};
  double diffuseScale = 1;
};

struct Radiance {
  glm::dvec3 emission{0}, ambient{0}, direct{0}, translucency{0};  // ambient: (A1) + (I1) + (I2)
  glm::dvec3 total() const { return emission + ambient + direct + translucency; }
};

// The tables the environment terms read (shading.md I1, I2), as the GPU was given them: the
// reference evaluates the lookups, in double, as shading.md states them.
struct EnvironmentInputs {
  const EnvironmentLighting& lighting;
  const BrdfLut& lut;
};

// `environment` is required when scene.environment is set or the surface has a sheen (its table). `visibility`: V_k of each light at
// the surface (shading.md S1; reference_occluders.h casts it), multiplying its direct term
// alone; empty, every light reaches the surface.
Radiance shade(const SurfaceInputs& s, const MaterialInputs& m, const ResolvedScene& scene, const EnvironmentInputs* environment = nullptr,
               const std::vector<double>& visibility = {});

}  // namespace lucent::reference
