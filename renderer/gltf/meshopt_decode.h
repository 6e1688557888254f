#pragma once
// EXT_meshopt_compression: bufferViews stored with meshoptimizer's vertex and index codecs
// (and its octahedral, quaternion and exponential filters) in a buffer of their own, while
// the buffer they stand for (the "fallback") holds no data.
#include "gltf/gltf_rewrite.h"

namespace lucent {

// Decodes every compressed view into the binary chunk and points the view there. Throws
// InputError naming the view for corrupt or out-of-range data.
void decodeMeshoptViews(GltfRewrite& gltf);

}  // namespace lucent
