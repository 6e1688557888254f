#pragma once
// Meshes whose thickness has a closed form (baking.md), built as bake::Mesh directly so the
// baker is tested without the renderer. Shared edges are bit-identical: the meshes are closed.
#include "bake_mesh.h"

namespace lucent::bake::test {

// A latitude-longitude sphere with UVs (u around, v from the north pole); one material.
Mesh uvSphere(double radius, int segments = 128, int rings = 64, glm::dvec3 centre = glm::dvec3(0));

// The same sphere whose two halves share one UV island (u mirrored about 0.5).
Mesh mirroredUvSphere(double radius);

// A box of half extents `half`, each face an n x n grid with its own island in a 3 x 2 atlas.
Mesh box(glm::dvec3 half, int n);

// An open square sheet in the xz plane, normal +y, UVs over [0,1]^2.
Mesh sheet(double half, int n);

}  // namespace lucent::bake::test
