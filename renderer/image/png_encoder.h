#pragma once
// PNG written with libspng, in process: the format of nearly every thumbnail, so writing one
// never loads OpenImageIO (image_codec.h: its 265 libraries cost a cold process more than
// the whole frame). zlib level 1 with the Up filter: at 512^2 about 6x faster than libpng's
// defaults, and smaller.
#include <cstdint>
#include <vector>

namespace lucent {

struct PngPixels {
  const float* values;  // interleaved, in [0, 1] (clamped)
  int width, height;
  int channels;  // 1 (grey), 3 (RGB) or 4 (RGBA, straight alpha)
  int bitDepth;  // 8 or 16
  bool linear;   // a data map: gAMA 1.0; else a display image: the sRGB chunk
};

// Throws std::runtime_error naming libspng's error.
std::vector<uint8_t> encodePng(const PngPixels& pixels);

}  // namespace lucent
