#include "image/png_encoder.h"

#include <cstdlib>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

#include <spng.h>

#include "image/quantise.h"

namespace lucent {
namespace {

struct ContextDeleter {
  void operator()(spng_ctx* ctx) const { spng_ctx_free(ctx); }
};

void check(int status, const char* what) {
  if (status != 0) throw std::runtime_error(std::string("cannot encode the PNG image: ") + what + ": " + spng_strerror(status));
}

uint8_t colourType(int channels) {
  switch (channels) {
    case 1: return SPNG_COLOR_TYPE_GRAYSCALE;
    case 3: return SPNG_COLOR_TYPE_TRUECOLOR;
    case 4: return SPNG_COLOR_TYPE_TRUECOLOR_ALPHA;
  }
  throw std::runtime_error("cannot encode the PNG image: " + std::to_string(channels) + " channels");
}

// libspng takes 16-bit samples in host order and stores them big-endian.
template <typename T>
void encodeSamples(spng_ctx* ctx, const float* values, size_t count) {
  const std::vector<T> samples = quantised<T>(values, count);
  check(spng_encode_image(ctx, samples.data(), samples.size() * sizeof(T), SPNG_FMT_PNG, SPNG_ENCODE_FINALIZE), "pixels");
}

}  // namespace

std::vector<uint8_t> encodePng(const PngPixels& p) {
  std::unique_ptr<spng_ctx, ContextDeleter> ctx(spng_ctx_new(SPNG_CTX_ENCODER));
  if (!ctx) throw std::runtime_error("cannot encode the PNG image: out of memory");
  check(spng_set_option(ctx.get(), SPNG_ENCODE_TO_BUFFER, 1), "buffer");
  check(spng_set_option(ctx.get(), SPNG_IMG_COMPRESSION_LEVEL, 1), "compression level");
  check(spng_set_option(ctx.get(), SPNG_FILTER_CHOICE, SPNG_FILTER_CHOICE_UP), "filter");

  spng_ihdr ihdr{};
  ihdr.width = static_cast<uint32_t>(p.width);
  ihdr.height = static_cast<uint32_t>(p.height);
  ihdr.bit_depth = static_cast<uint8_t>(p.bitDepth);
  ihdr.color_type = colourType(p.channels);
  check(spng_set_ihdr(ctx.get(), &ihdr), "header");
  if (p.linear)
    check(spng_set_gama(ctx.get(), 1.0), "gAMA");
  else
    check(spng_set_srgb(ctx.get(), 0), "sRGB");  // rendering intent: perceptual
  char keyword[] = "Software", text[] = "lucent";
  spng_text software{};
  std::memcpy(software.keyword, keyword, sizeof keyword);
  software.type = SPNG_TEXT;
  software.length = sizeof text - 1;
  software.text = text;
  check(spng_set_text(ctx.get(), &software, 1), "text");

  const size_t count = size_t(p.width) * p.height * p.channels;
  if (p.bitDepth == 16)
    encodeSamples<uint16_t>(ctx.get(), p.values, count);
  else
    encodeSamples<uint8_t>(ctx.get(), p.values, count);
  size_t size = 0;
  int status = 0;
  void* png = spng_get_png_buffer(ctx.get(), &size, &status);
  check(status, "buffer");
  std::vector<uint8_t> bytes(static_cast<uint8_t*>(png), static_cast<uint8_t*>(png) + size);
  std::free(png);
  return bytes;
}

}  // namespace lucent
