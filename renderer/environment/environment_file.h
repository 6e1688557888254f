#pragma once
// An environment named by a scene (scene.md "environment"): an equirectangular Radiance .hdr or
// OpenEXR, told apart by their first bytes, both decoded by OpenImageIO in the image codec
// module (loaded only for one). The header is read first: a map larger than the limit is
// refused before its pixels are decoded, and the decode stops when the request is cancelled.
#include <cstdint>
#include <string>
#include <vector>

#include "core/cancellation.h"
#include "environment/equirect_image.h"

namespace lucent {

inline constexpr int kMaxEnvironmentWidth = 8192;  // and half that in height (limits.md)
// Texels above it are clamped to it, so that the box chain's sums stay finite in float.
inline constexpr float kMaxEnvironmentRadiance = 1e30f;

// Throws InputError naming `name` when the bytes are not an .hdr or .exr image of at most
// kMaxEnvironmentWidth x kMaxEnvironmentWidth / 2 pixels with finite, non-negative texels.
// Throws Cancelled when `cancel` fires during the decode.
EquirectImage decodeEnvironmentFile(const std::vector<uint8_t>& bytes, const std::string& name,
                                    const Cancellation& cancel = Cancellation::none());

}  // namespace lucent
