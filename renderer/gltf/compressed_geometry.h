#pragma once
// Mesh compression extensions, which tinygltf does not decode: EXT_meshopt_compression
// (meshoptimizer) and KHR_draco_mesh_compression (Draco). A file that uses either is
// rewritten first into a plain GLB that tinygltf reads (gltf_rewrite.h), with the
// extensions taken out.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/file_resolver.h"
#include "gltf/gltf_parse.h"

namespace lucent {

// The plain GLB, or nothing when the file uses neither extension. `doc` is the file's JSON,
// `chunks` where parseGltf found it; the decoded data is held to `maxDecodedBytes`, and the
// decode stops when `cancel` fires (GltfRewrite).
std::optional<std::vector<uint8_t>> decodeCompressedGeometry(const nlohmann::json& doc, const GlbChunks& chunks, const std::string& name,
                                                             const FileResolver& resolver, uint64_t maxDecodedBytes,
                                                             const Cancellation& cancel);

}  // namespace lucent
