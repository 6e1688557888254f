#include "image/texture_decode.h"

#include <algorithm>
#include <climits>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>

// glTF 2.0's two core formats, each by its format's well-kept library: PNG by libspng, JPEG by
// libjpeg-turbo. Each decodes straight into the RGBA8 the renderer keeps, one allocation sized
// from the header (stb_image, before, grew its output as it inflated and was copied once more:
// a third of a 2048^2 texture's upload was those copies and their page faults).
#include <jpeglib.h>
#include <spng.h>

#include "core/error.h"
#include "image/mip_chain.h"

namespace lucent {
namespace {

enum class Codec { Png, Jpeg };

std::optional<Codec> codecOf(const std::vector<uint8_t>& b) {
  static const uint8_t pngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (b.size() >= 8 && std::memcmp(b.data(), pngSignature, 8) == 0) return Codec::Png;
  if (b.size() >= 3 && b[0] == 0xff && b[1] == 0xd8 && b[2] == 0xff) return Codec::Jpeg;  // SOI, then a marker
  return std::nullopt;
}

InputError notDecodable(const std::string& name, const std::string& why) {
  return InputError(name, "texture could not be decoded: " + why);
}

// ---- PNG (libspng)

using PngReader = std::unique_ptr<spng_ctx, decltype(&spng_ctx_free)>;

// Ancillary chunks (text, ICC profiles) are kept up to this many bytes, compressed or not: a
// zTXt chunk of a few kB can inflate to gigabytes.
constexpr size_t kPngChunkLimit = 1 << 24;

// A reader over `encoded`. A chunk whose CRC is wrong is read as it is, as stb_image read it: a
// texture with a damaged checksum is drawn, not refused.
PngReader pngReader(const std::vector<uint8_t>& encoded) {
  PngReader png(spng_ctx_new(0), &spng_ctx_free);
  if (!png) throw std::bad_alloc();
  spng_set_crc_action(png.get(), SPNG_CRC_USE, SPNG_CRC_USE);
  spng_set_chunk_limits(png.get(), kPngChunkLimit, kPngChunkLimit);
  spng_set_png_buffer(png.get(), encoded.data(), encoded.size());
  return png;
}

std::optional<std::pair<int, int>> pngDimensions(const std::vector<uint8_t>& encoded) {
  const PngReader png = pngReader(encoded);
  spng_ihdr ihdr{};
  if (spng_get_ihdr(png.get(), &ihdr) != 0 || ihdr.width > INT32_MAX || ihdr.height > INT32_MAX) return std::nullopt;
  return std::pair{static_cast<int>(ihdr.width), static_cast<int>(ihdr.height)};
}

// Any PNG (palette, grey, 16 bits, interlaced) as RGBA8, tRNS applied, gamma not: glTF's
// colour textures are sRGB and its data textures linear, whatever a gAMA chunk says.
void decodePng(const std::vector<uint8_t>& encoded, const std::string& name, DecodedImage& image) {
  const PngReader png = pngReader(encoded);
  size_t bytes = 0;
  int error = spng_decoded_image_size(png.get(), SPNG_FMT_RGBA8, &bytes);
  if (error == 0 && bytes != image.rgba.size()) error = SPNG_EOVERFLOW;
  if (error == 0) error = spng_decode_image(png.get(), image.rgba.data(), bytes, SPNG_FMT_RGBA8, SPNG_DECODE_TRNS);
  if (error != 0) throw notDecodable(name, spng_strerror(error));
}

// ---- JPEG (libjpeg-turbo)

// libjpeg reports a fatal error through error_exit, which must not return: it jumps back into
// jpegRead with the message. Its warnings (corrupt data, a file cut short, whose missing rows
// are grey) are not errors: the texture is drawn whole, as a browser draws it.
struct JpegErrors {
  jpeg_error_mgr manager;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

[[noreturn]] void jpegErrorExit(j_common_ptr info) {
  auto* errors = reinterpret_cast<JpegErrors*>(info->err);
  info->err->format_message(info, errors->message);
  std::longjmp(errors->jump, 1);
}
void jpegWarning(j_common_ptr, int) {}

// A progressive JPEG can repeat its scans until one costs minutes; libjpeg-turbo's own tools
// stop at 500.
constexpr int kMaxJpegScans = 500;
void jpegScanLimit(j_common_ptr info) {
  const auto* d = reinterpret_cast<j_decompress_ptr>(info);
  if (d->input_scan_number > kMaxJpegScans) {
    std::snprintf(reinterpret_cast<JpegErrors*>(info->err)->message, JMSG_LENGTH_MAX, "more than %d progressive scans", kMaxJpegScans);
    std::longjmp(reinterpret_cast<JpegErrors*>(info->err)->jump, 1);
  }
}

// libjpeg's own buffers, bounded by the image they decode: a progressive image keeps its
// coefficients, 2 bytes a sample (6 a pixel, 1.5 an RGBA8 byte), and the rest is rows and tables.
constexpr uint64_t kJpegWorkingBytesPerImageByte = 2, kJpegWorkingBytes = 16 << 20;

struct JpegHeader {
  int width = 0, height = 0;
  bool cmyk = false;  // four channels (CMYK or YCCK), stored inverted as Adobe's files do
};

// Reads the header into `header` and, where `rgba` is given (width x height x 4 bytes), decodes
// into it: RGB as RGBA, grey as grey RGB, CMYK as its channels (cmykToRgba turns them). Returns
// null, or libjpeg's message. `memoryLimit` bounds libjpeg's own buffers (a progressive image's
// coefficients). No C++ object lives in this function: an error longjmps back into it.
const char* jpegRead(const std::vector<uint8_t>& encoded, uint64_t memoryLimit, JpegHeader& header, uint8_t* rgba, JpegErrors& errors) {
  jpeg_decompress_struct d;
  jpeg_progress_mgr progress{};
  d.err = jpeg_std_error(&errors.manager);
  errors.manager.error_exit = jpegErrorExit;
  errors.manager.emit_message = jpegWarning;
  if (setjmp(errors.jump)) {
    jpeg_destroy_decompress(&d);
    return errors.message;
  }
  jpeg_create_decompress(&d);
  d.mem->max_memory_to_use = static_cast<long>(std::clamp<uint64_t>(memoryLimit, 1, LONG_MAX));  // 0 would be none
  progress.progress_monitor = jpegScanLimit;
  d.progress = &progress;
  jpeg_mem_src(&d, encoded.data(), static_cast<unsigned long>(encoded.size()));
  jpeg_read_header(&d, TRUE);
  header = {static_cast<int>(d.image_width), static_cast<int>(d.image_height), d.num_components == 4};
  if (rgba) {
    d.out_color_space = header.cmyk ? JCS_CMYK : JCS_EXT_RGBA;
    jpeg_start_decompress(&d);
    const size_t stride = size_t(d.output_width) * 4;
    while (d.output_scanline < d.output_height) {
      JSAMPROW row = rgba + d.output_scanline * stride;
      jpeg_read_scanlines(&d, &row, 1);
    }
    jpeg_finish_decompress(&d);
  }
  jpeg_destroy_decompress(&d);
  return nullptr;
}

// Inverted CMYK (Adobe's) to RGB, as stb_image and browsers read it: R = C x K / 255.
void cmykToRgba(std::vector<uint8_t>& pixels) {
  for (size_t i = 0; i < pixels.size(); i += 4) {
    const unsigned k = pixels[i + 3];
    for (int c = 0; c < 3; ++c) pixels[i + c] = static_cast<uint8_t>((pixels[i + c] * k + 127) / 255);
    pixels[i + 3] = 255;
  }
}

std::optional<std::pair<int, int>> jpegDimensions(const std::vector<uint8_t>& encoded) {
  JpegErrors errors;
  JpegHeader header;
  if (encoded.size() > ULONG_MAX || jpegRead(encoded, LONG_MAX, header, nullptr, errors)) return std::nullopt;
  return std::pair{header.width, header.height};
}

void decodeJpeg(const std::vector<uint8_t>& encoded, const std::string& name, uint64_t memoryLimit, DecodedImage& image) {
  JpegErrors errors;
  JpegHeader header;
  if (const char* error = jpegRead(encoded, memoryLimit, header, image.rgba.data(), errors)) throw notDecodable(name, error);
  if (header.width != image.width || header.height != image.height) throw notDecodable(name, "its size changed between two reads");
  if (header.cmyk) cmykToRgba(image.rgba);
}

}  // namespace

std::pair<int, int> imageDimensions(const std::vector<uint8_t>& encoded, const std::string& name) {
  const std::optional<Codec> codec = codecOf(encoded);
  const auto size = !codec ? std::nullopt : *codec == Codec::Png ? pngDimensions(encoded) : jpegDimensions(encoded);
  if (!size || size->first <= 0 || size->second <= 0) throw InputError(name, "texture is not a PNG or JPEG image that can be decoded");
  return *size;
}

uint64_t decodedBytes(const std::vector<uint8_t>& encoded, const std::string& name, const TextureLimits& limits, uint64_t budget) {
  const auto [w, h] = imageDimensions(encoded, name);
  if (w > limits.maxDimension || h > limits.maxDimension)
    throw InputError(name,
                     "texture is " + std::to_string(w) + "x" + std::to_string(h) + "; at most " + std::to_string(limits.maxDimension) +
                         " pixels a side are allowed",
                     InputErrorKind::TooLarge);
  const uint64_t bytes = uint64_t(w) * uint64_t(h) * 4;
  if (bytes > budget)
    throw InputError(name,
                     "decoding this " + std::to_string(w) + "x" + std::to_string(h) +
                         " texture would exceed the decoded texture limit of " + std::to_string(limits.maxDecodedBytes) + " bytes",
                     InputErrorKind::TooLarge);
  return bytes;
}

DecodedImage decodeImage(const std::vector<uint8_t>& encoded, const std::string& name, const TextureLimits& limits, uint64_t& budget) {
  const uint64_t bytes = decodedBytes(encoded, name, limits, budget);
  const auto [w, h] = imageDimensions(encoded, name);
  // Room for the mip chain after the image, which buildMipChain fills in place: reserved, not
  // touched, it costs no memory until then.
  DecodedImage image{w, h, {}};
  image.rgba.reserve(mipChainBytes(uint32_t(w), uint32_t(h)));
  image.rgba.resize(bytes);
  if (codecOf(encoded) == Codec::Png)
    decodePng(encoded, name, image);
  else
    decodeJpeg(encoded, name, kJpegWorkingBytesPerImageByte * bytes + kJpegWorkingBytes, image);
  budget -= bytes;
  return image;
}

}  // namespace lucent
