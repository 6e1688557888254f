#pragma once
// Encoding a RenderedImage with OpenImageIO: PNG 8/16, JPEG, WebP, EXR half/float with the
// AOV layers as extra channels (<aov>.R, .G, .B; depth.Z).
#include <string>
#include <vector>

#include "image/image_format.h"
#include "image/rendered_image.h"

namespace lucent {

// Writes `image` to `path` atomically: to a temporary name beside it, renamed once complete,
// so that a failure never leaves a partial file.
void writeImage(const RenderedImage& image, const EncodeOptions& options, const std::string& path);

// The encoded bytes, for the service.
std::vector<uint8_t> encodeImage(const RenderedImage& image, const EncodeOptions& options);

// Views of one size (a turntable's) as an animated WebP, each shown `frameMs`, looping; the
// format must be WebP (its quality is the frames').
std::vector<uint8_t> encodeAnimation(const std::vector<RenderedImage>& views, const EncodeOptions& options, int frameMs);

// Views of one size as one image: ceil(sqrt(N)) a row (sheetCells), left to right then top to
// bottom, their AOVs alike; a cell past the last view is transparent.
struct SheetCells {
  int columns, rows;
};
SheetCells sheetCells(int views);
RenderedImage contactSheet(const std::vector<RenderedImage>& views);

// A square map (a baked thickness, linear) of one channel (grey) or three (R G B, `values`
// channel after channel): PNG 8/16 or EXR half/float.
std::vector<uint8_t> encodeMap(const std::vector<float>& values, int resolution, ImageFormat format, int bitDepth, int channels = 1);

// Any file, written to a temporary name beside `path` and renamed once complete.
void writeFileAtomically(const std::string& path, const std::vector<uint8_t>& bytes);

}  // namespace lucent
