#pragma once
// The glTF parse shared by the loader and the writer (internal to the renderer library):
// the GLB chunk table and the required extensions checked first, compressed geometry
// decoded (compressed_geometry.h), files read only through `resolver`, images kept encoded.
#include <tiny_gltf.h>

#include "model.h"

namespace lucent {

// A GLB's JSON chunk and its binary chunk (none: nullptr). `bytes` must have passed the
// chunk-table check parseGltf makes first.
struct GlbChunks {
  std::string_view json;
  const uint8_t* bin = nullptr;
  size_t binSize = 0;
};
GlbChunks glbChunks(const std::vector<uint8_t>& bytes);

tinygltf::Model parseGltf(const std::vector<uint8_t>& bytes, const std::string& name, const FileResolver& resolver);

}  // namespace lucent
