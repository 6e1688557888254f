#pragma once
// The lighting that is the same for every request, from the tables compiled in
// (builtin_tables.h): the split-sum BRDF table, and the built-in studio's SH and prefiltered
// levels (studio_environment.h).
#include "environment/brdf_lut.h"
#include "environment/environment_lighting.h"

namespace lucent {

const BrdfLut& brdfLut();
const EnvironmentLighting& studioLighting();

}  // namespace lucent
