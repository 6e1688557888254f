#pragma once
// Grows the islands of a map into the empty texels around them, one ring a pass: an empty
// texel with a filled 8-neighbour takes their mean. After `passes` passes every empty texel
// within `passes` texels (Chebyshev) of a filled one is filled, so bilinear filtering and
// mipmaps never read the empty space between islands; texels farther away stay 0.
// Neighbours wrap around the edges, as the map's repeat sampler does.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace lucent::bake {

// `filled` marks the texels with a value; both are updated in place.
void dilate(std::vector<float>& map, std::vector<uint8_t>& filled, int resolution, int passes);

}  // namespace lucent::bake
