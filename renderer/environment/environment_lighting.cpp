#include "environment/environment_lighting.h"

namespace lucent {

EnvironmentLighting computeEnvironmentLighting(const EquirectImage& radiance) {
  EquirectImage projected = radiance;
  while (projected.width > 512) projected = halved(projected);
  return {projectIrradiance(projected), prefilterSpecular(radiance)};
}

}  // namespace lucent
