#pragma once
// Encoding a RenderedImage with OpenImageIO: PNG 8/16, JPEG, WebP, EXR half/float with the
// AOV layers as extra channels (<aov>.R, .G, .B; depth.Z).
#include <string>
#include <vector>

#include "renderer.h"
#include "scene_description.h"

namespace lucent {

// Writes `image` to `path` atomically: to a temporary name beside it, renamed once complete,
// so that a failure never leaves a partial file.
void writeImage(const RenderedImage& image, const OutputDescription& output, const std::string& path);

// The encoded bytes, for the service.
std::vector<uint8_t> encodeImage(const RenderedImage& image, const OutputDescription& output);

const char* mimeType(ImageFormat format);

}  // namespace lucent
