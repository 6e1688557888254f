#pragma once
// The built-in environment (scene.md "environment", the default): a neutral grey studio, so
// that a metal has something to reflect and a model reads the same from every side. A dim
// floor, walls that brighten towards a large round softbox overhead, and two tall strip
// softboxes low on either side (at azimuths 60 and -120 degrees), which draw the highlights a
// metal's silhouette needs. No colour: it adds light, never a cast.
#include <glm/glm.hpp>

#include "environment/equirect_image.h"

namespace lucent {

// Radiance arriving from direction d (unit, world space, +Y up).
glm::dvec3 studioRadiance(const glm::dvec3& d);

// studioRadiance as a 256 x 128 map, at each texel's centre (its edges are wider than a texel).
const EquirectImage& studioEnvironment();

}  // namespace lucent
