#pragma once
// EXT_meshopt_compression: bufferViews stored with meshoptimizer's vertex and index codecs
// (and its octahedral, quaternion and exponential filters), in a buffer of their own while
// the buffer they stand for (the "fallback") holds no data. tinygltf knows nothing of it, so
// such a file is rewritten first into a plain GLB that it reads: every compressed view
// decoded into the binary chunk, the fallback buffers dropped, the extension removed.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "model.h"

namespace lucent {

// The decoded views together may not exceed this (a few bytes of zeros decode to gigabytes).
inline constexpr uint64_t kMaxMeshoptDecodedBytes = uint64_t(1) << 30;

// The plain GLB, or nothing when the file does not use EXT_meshopt_compression. `binary`:
// `bytes` is a GLB (already checked by checkGlbStructure). Throws InputError naming the
// bufferView at fault for corrupt or out-of-range data, TooLarge past the limit above.
std::optional<std::vector<uint8_t>> decodeMeshoptCompression(const std::vector<uint8_t>& bytes, bool binary, const std::string& name,
                                                             const FileResolver& resolver);

}  // namespace lucent
