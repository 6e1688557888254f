#pragma once
// The glTF parse shared by the loader and the writer (internal to the renderer library):
// the GLB chunk table and the required extensions checked first, compressed geometry
// decoded (compressed_geometry.h), files read only through `resolver`, images kept encoded.
#include <tiny_gltf.h>

#include "core/file_resolver.h"
#include "gltf/glb_container.h"
#include "gltf/gltf_loader.h"
#include "model/model.h"

namespace lucent {

// `cancel` stops the decoding of compressed geometry.
tinygltf::Model parseGltf(const std::vector<uint8_t>& bytes, const std::string& name, const FileResolver& resolver,
                          const ModelLimits& limits = {}, const Cancellation& cancel = Cancellation::none());

}  // namespace lucent
