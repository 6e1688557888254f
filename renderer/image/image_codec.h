#pragma once
// The boundary to OpenImageIO: the writer of JPEG and EXR (PNG and WebP are png_encoder.h's and
// webp_encoder.h's) and the reader of environment maps (environment/environment_file.h), which
// live in its own module (liblucent_image_codec.so), loaded on first use. Debian's
// OpenImageIO brings 265 libraries; in the process's global scope they cost every start 0.2 s
// and every later dlopen (lavapipe, LLVM) their symbol lookups, and loading them costs a cold
// process about 0.5 s, so a process that writes none of those formats never loads them. A
// plain C struct crosses the boundary.
#include <cstddef>

namespace lucent {

// The encoded file goes to `deliver` (in memory: the service sends it, the command line
// writes it atomically), never to a path of the module's choosing.
struct ImageWriteRequest {
  const char* plugin;  // OpenImageIO format name: "jpeg", "openexr" (bench/encode_bench: "webp")
  int width, height;
  int channelCount;
  const char* const* channelNames;
  const float* pixels;  // interleaved, channelCount a pixel
  int bitDepth;         // of the file: 8, 16 (EXR half) or 32 (EXR float)
  int quality;          // JPEG (and WebP)
  bool straightAlpha;   // channel 3 is unassociated alpha
  bool linear;          // a data map: tagged linear, not sRGB
  void (*deliver)(void* context, const unsigned char* bytes, size_t size);
  void* context;
};

// Returns false and fills `error` when the file cannot be written.
using WriteImageFunction = bool (*)(const ImageWriteRequest* request, char* error, size_t errorSize);
inline constexpr const char* kWriteImageSymbol = "lucent_write_image";

// An image read from memory as RGB floats (one channel is repeated, a fourth dropped).
struct ImageReadRequest {
  const char* format;  // the file name extension OpenImageIO picks its reader by: "exr", "hdr"
  const unsigned char* bytes;
  size_t size;
  // Called once with the image's size, before any pixel is decoded: where its width x height x 3
  // floats go, or null to refuse it.
  float* (*allocate)(void* context, int width, int height);
  // Asked between bands of scanlines while pixels are decoded: true stops the read (null: never).
  bool (*cancelled)(void* context);
  void* context;
};
using ReadImageFunction = bool (*)(const ImageReadRequest* request, char* error, size_t errorSize);
inline constexpr const char* kReadImageSymbol = "lucent_read_image";

// The module's writer and reader, loaded once (thread-safe). Throws std::runtime_error if the
// module cannot be loaded: $LUCENT_IMAGE_CODEC, else beside the executable, else where the
// build put it.
WriteImageFunction imageWriter();
ReadImageFunction imageReader();

}  // namespace lucent
