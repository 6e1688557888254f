#include "gltf/compressed_geometry.h"

#include "core/file_resolver.h"
#include "gltf/draco_decode.h"
#include "gltf/gltf_rewrite.h"
#include "gltf/meshopt_decode.h"

namespace lucent {

std::optional<std::vector<uint8_t>> decodeCompressedGeometry(const nlohmann::json& doc, const GlbChunks& chunks, const std::string& name,
                                                             const FileResolver& resolver, uint64_t maxDecodedBytes,
                                                             const Cancellation& cancel) {
  if (!doc.is_object()) return std::nullopt;  // tinygltf names the parse error
  const bool meshopt = usesExtension(doc, "EXT_meshopt_compression"), draco = usesExtension(doc, "KHR_draco_mesh_compression");
  if (!meshopt && !draco) return std::nullopt;
  GltfRewrite gltf(doc, chunks, name, resolver, maxDecodedBytes, cancel);
  if (meshopt) decodeMeshoptViews(gltf);
  if (draco) decodeDracoPrimitives(gltf);
  return gltf.finish({"EXT_meshopt_compression", "KHR_draco_mesh_compression"});
}

}  // namespace lucent
