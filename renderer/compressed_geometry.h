#pragma once
// Mesh compression extensions, which tinygltf does not decode: EXT_meshopt_compression
// (meshoptimizer) and KHR_draco_mesh_compression (Draco). A file that uses either is
// rewritten first into a plain GLB that tinygltf reads (gltf_rewrite.h), with the
// extensions taken out.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "model.h"

namespace lucent {

// The plain GLB, or nothing when the file uses neither extension. `binary`: `bytes` is a GLB
// whose chunk table parseGltf has checked.
std::optional<std::vector<uint8_t>> decodeCompressedGeometry(const std::vector<uint8_t>& bytes, bool binary, const std::string& name,
                                                             const FileResolver& resolver);

}  // namespace lucent
