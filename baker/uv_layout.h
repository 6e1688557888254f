#pragma once
// UvLayout: a material's triangles rasterised into its TEXCOORD_0 layout at the map's
// resolution. Every texel centre a triangle covers becomes a surface point (position and
// normal interpolated there); texels no triangle covers stay empty for dilation. UVs
// outside [0,1] wrap, as the map's repeat sampler reads them. A texel that a second
// triangle also covers is counted as overlapping (mirrored or stacked islands): one map
// cannot hold two surfaces there.
#include <cstdint>
#include <vector>

#include "bake_mesh.h"
#include "surface_point.h"

namespace lucent::bake {

struct UvLayout {
  int resolution = 0;
  std::vector<int32_t> texelPoint;   // per texel, row 0 = v 0: index into points, -1 = empty
  std::vector<SurfacePoint> points;  // key = texel index
  uint64_t overlappingTexels = 0;    // covered more than once (the first triangle keeps it)
  uint64_t oversizedTriangles = 0;   // spanning more than the whole map: they overlap themselves; not rasterised
  double overlapFraction() const {
    const double covered = static_cast<double>(points.size() + overlappingTexels);
    return covered > 0 ? (overlappingTexels + oversizedTriangles) / covered : 0.0;
  }
};

UvLayout rasterizeUvLayout(const Mesh& mesh, int material, int resolution);

// The fraction of the map a material's UV triangles cover, at most 1 (overlaps counted
// once each): what the rasteriser will produce, known before it allocates anything.
double uvCoverage(const Mesh& mesh, int material);

}  // namespace lucent::bake
