#pragma once
// KHR_draco_mesh_compression: a primitive's indices and attributes stored as one Draco
// mesh in a bufferView; its accessors give the types and counts the decoded data takes.
#include "gltf/gltf_rewrite.h"

namespace lucent {

// Decodes every compressed primitive with Debian's libdraco into new views of the binary
// chunk, pointing the primitive's accessors there. Throws InputError naming the primitive
// for corrupt data or accessors the Draco mesh cannot fill.
void decodeDracoPrimitives(GltfRewrite& gltf);

}  // namespace lucent
