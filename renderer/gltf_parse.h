#pragma once
// The glTF parse shared by the loader and the writer (internal to the renderer library):
// the GLB chunk table and the required extensions checked first, compressed geometry
// decoded (compressed_geometry.h), files read only through `resolver`, images kept encoded.
#include <tiny_gltf.h>

#include "model.h"

namespace lucent {

// A glTF's JSON (a GLB's first chunk, or a .gltf's whole text) and a GLB's binary chunk
// (none: nullptr), as parseGltf found them.
struct GlbChunks {
  std::string_view json;
  const uint8_t* bin = nullptr;
  size_t binSize = 0;
};

tinygltf::Model parseGltf(const std::vector<uint8_t>& bytes, const std::string& name, const FileResolver& resolver);

}  // namespace lucent
