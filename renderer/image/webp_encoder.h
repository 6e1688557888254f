#pragma once
// WebP written with libwebp, in process, as PNG is with libspng (png_encoder.h): through the
// OpenImageIO module a 256² thumbnail took 252-260 ms against PNG's 1.3 ms (issue 12), for
// OpenImageIO's loading and its slow default method. Lossy at the output's quality, with
// libwebp's method kWebpMethod (its speed/size trade-off, 0 fastest .. 6 smallest) and
// lossless alpha, so that a transparent background keeps exact edges.
#include <cstdint>
#include <vector>

namespace lucent {

// bench/encode_bench (512² Suzanne, quality 90): method 2 encodes in 0.87x PNG's time to 5.6 kB;
// method 0 is no faster and 3.5x larger, method 4 takes twice as long for a file 8 % smaller,
// and OpenImageIO's path (method 6) took 36x PNG's time.
inline constexpr int kWebpMethod = 2;

struct WebpPixels {
  const float* values;  // interleaved, in [0, 1] (clamped), sRGB-encoded
  int width, height;
  int channels;  // 3 (RGB) or 4 (RGBA, straight alpha)
  int quality;   // 1..100
};

// Throws std::runtime_error naming libwebp's error.
std::vector<uint8_t> encodeWebp(const WebpPixels& pixels, int method = kWebpMethod);

// An animated WebP (libwebpmux's WebPAnimEncoder) of `frames`, each of the first's size and
// encoded as encodeWebp encodes a still, shown `frameMs` each, looping forever.
std::vector<uint8_t> encodeWebpAnimation(const std::vector<WebpPixels>& frames, int frameMs, int method = kWebpMethod);

}  // namespace lucent
