#include "image/webp_encoder.h"

#include <stdexcept>
#include <string>

#include <webp/encode.h>
#include <webp/mux.h>

#include "image/quantise.h"

namespace lucent {
namespace {

// libwebp's C objects, freed whichever way the encode ends.
struct Picture : WebPPicture {
  Picture() {
    if (!WebPPictureInit(this)) throw std::runtime_error("libwebp: version mismatch");
  }
  ~Picture() { WebPPictureFree(this); }
};
struct MemoryWriter : WebPMemoryWriter {
  MemoryWriter() { WebPMemoryWriterInit(this); }
  ~MemoryWriter() { WebPMemoryWriterClear(this); }
};

const char* errorName(WebPEncodingError e) {
  switch (e) {
    case VP8_ENC_OK: return "no error";
    case VP8_ENC_ERROR_OUT_OF_MEMORY: return "out of memory";
    case VP8_ENC_ERROR_BITSTREAM_OUT_OF_MEMORY: return "out of memory for the bitstream";
    case VP8_ENC_ERROR_NULL_PARAMETER: return "a null parameter";
    case VP8_ENC_ERROR_INVALID_CONFIGURATION: return "an invalid configuration";
    case VP8_ENC_ERROR_BAD_DIMENSION: return "a picture too large for WebP (16383 pixels a side at most)";
    case VP8_ENC_ERROR_PARTITION0_OVERFLOW: return "partition 0 overflowed";
    case VP8_ENC_ERROR_PARTITION_OVERFLOW: return "a partition overflowed";
    case VP8_ENC_ERROR_BAD_WRITE: return "a failed write";
    case VP8_ENC_ERROR_FILE_TOO_BIG: return "a file larger than 4 GiB";
    case VP8_ENC_ERROR_USER_ABORT: return "an abort";
    case VP8_ENC_ERROR_LAST: break;
  }
  return "an unknown error";
}

// Lossy at the quality, alpha lossless.
WebPConfig configAt(int quality, int method) {
  WebPConfig config;
  if (!WebPConfigPreset(&config, WEBP_PRESET_DEFAULT, static_cast<float>(quality))) throw std::runtime_error("libwebp: version mismatch");
  config.method = method;
  config.alpha_quality = 100;
  if (!WebPValidateConfig(&config)) throw std::runtime_error("libwebp: invalid configuration");
  return config;
}

// `argb`: kept as ARGB, which an animation's encoder converts itself (a still's is imported to YUV).
void importPixels(Picture& picture, const WebpPixels& p, bool argb = false) {
  const std::vector<uint8_t> samples = quantised<uint8_t>(p.values, size_t(p.width) * p.height * p.channels);
  picture.use_argb = argb ? 1 : 0;
  picture.width = p.width;
  picture.height = p.height;
  const int stride = p.width * p.channels;
  const int imported =
      p.channels == 4 ? WebPPictureImportRGBA(&picture, samples.data(), stride) : WebPPictureImportRGB(&picture, samples.data(), stride);
  if (!imported) throw std::runtime_error("libwebp: out of memory importing the picture");
}

struct AnimationEncoder {
  WebPAnimEncoder* encoder;
  AnimationEncoder(int width, int height) {
    WebPAnimEncoderOptions options;
    if (!WebPAnimEncoderOptionsInit(&options)) throw std::runtime_error("libwebpmux: version mismatch");
    options.anim_params.loop_count = 0;  // forever
    encoder = WebPAnimEncoderNew(width, height, &options);
    if (!encoder)
      throw std::runtime_error("libwebpmux: cannot start an animation of " + std::to_string(width) + "x" + std::to_string(height));
  }
  ~AnimationEncoder() { WebPAnimEncoderDelete(encoder); }
  [[noreturn]] void fail(const char* what) const {
    throw std::runtime_error(std::string("cannot encode the animated WebP image: ") + what + ": " + WebPAnimEncoderGetError(encoder));
  }
};

}  // namespace

std::vector<uint8_t> encodeWebpAnimation(const std::vector<WebpPixels>& frames, int frameMs, int method) {
  if (frames.empty()) throw std::runtime_error("an animation needs a frame");
  AnimationEncoder animation(frames[0].width, frames[0].height);
  int timestamp = 0;
  for (const WebpPixels& frame : frames) {
    const WebPConfig config = configAt(frame.quality, method);
    Picture picture;
    importPixels(picture, frame, true);
    if (!WebPAnimEncoderAdd(animation.encoder, &picture, timestamp, &config)) animation.fail("adding a frame");
    timestamp += frameMs;
  }
  if (!WebPAnimEncoderAdd(animation.encoder, nullptr, timestamp, nullptr)) animation.fail("ending the last frame");
  WebPData data;
  WebPDataInit(&data);
  if (!WebPAnimEncoderAssemble(animation.encoder, &data)) animation.fail("assembling");
  std::vector<uint8_t> bytes(data.bytes, data.bytes + data.size);
  WebPDataClear(&data);
  return bytes;
}

std::vector<uint8_t> encodeWebp(const WebpPixels& p, int method) {
  const WebPConfig config = configAt(p.quality, method);
  Picture picture;
  importPixels(picture, p);
  MemoryWriter writer;
  picture.writer = WebPMemoryWrite;
  picture.custom_ptr = &writer;
  if (!WebPEncode(&config, &picture))
    throw std::runtime_error(std::string("cannot encode the WebP image: libwebp reports ") + errorName(picture.error_code));
  return {writer.mem, writer.mem + writer.size};
}

}  // namespace lucent
