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
#include <jerror.h>  // JERR_NO_BACKING_STORE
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

// Ancillary chunks (text, ICC profiles), which lucent never reads, may hold this many bytes,
// compressed or inflated; a PNG with more is refused: a zTXt chunk of a few kB can inflate to
// gigabytes.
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

// The header's size (none: what went wrong instead).
struct Dimensions {
  std::optional<std::pair<int, int>> size;
  std::string why;
};

Dimensions pngDimensions(const std::vector<uint8_t>& encoded) {
  const PngReader png = pngReader(encoded);
  spng_ihdr ihdr{};
  if (const int error = spng_get_ihdr(png.get(), &ihdr)) return {std::nullopt, spng_strerror(error)};
  if (ihdr.width > INT32_MAX || ihdr.height > INT32_MAX) return {std::nullopt, "its size is out of range"};
  return {std::pair{static_cast<int>(ihdr.width), static_cast<int>(ihdr.height)}, ""};
}

// Any PNG (palette, grey, 16 bits, interlaced) as RGBA8, tRNS applied, gamma not: glTF's
// colour textures are sRGB and its data textures linear, whatever a gAMA chunk says.
void decodePng(const std::vector<uint8_t>& encoded, const std::string& name, DecodedImage& image) {
  const PngReader png = pngReader(encoded);
  size_t bytes = 0;
  int error = spng_decoded_image_size(png.get(), SPNG_FMT_RGBA8, &bytes);
  if (error == 0 && bytes != image.rgba.size()) throw notDecodable(name, "its decoded size differs from its header's");
  if (error == 0) error = spng_decode_image(png.get(), image.rgba.data(), bytes, SPNG_FMT_RGBA8, SPNG_DECODE_TRNS);
  if (error != 0) throw notDecodable(name, spng_strerror(error));
}

// ---- JPEG (libjpeg-turbo)

// A JPEG decode's state, which libjpeg's callbacks reach through client_data. libjpeg reports a
// fatal error through error_exit, which must not return: it jumps back into jpegRead with the
// message. Its warnings (corrupt data, a file cut short, whose missing rows are grey) are not
// errors: the texture is drawn whole, as a browser draws it. The decompressor lives here, not
// in jpegRead's frame, so that nothing jpegRead changes after setjmp is lost by the jump.
struct JpegSession {
  jpeg_decompress_struct d;
  jpeg_error_mgr errors;
  jpeg_progress_mgr progress;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX] = "";
  const Cancellation* cancel = nullptr;
  bool cancelled = false;
};

JpegSession& sessionOf(j_common_ptr info) { return *static_cast<JpegSession*>(info->client_data); }

[[noreturn]] void jpegFail(JpegSession& s, const char* message) {
  std::snprintf(s.message, JMSG_LENGTH_MAX, "%s", message);
  std::longjmp(s.jump, 1);
}

[[noreturn]] void jpegErrorExit(j_common_ptr info) {
  JpegSession& s = sessionOf(info);
  // Past its working memory (jmemnobs has no backing store to spill to).
  if (info->err->msg_code == JERR_NO_BACKING_STORE) jpegFail(s, "it needs more working memory than an image of its size may take");
  char message[JMSG_LENGTH_MAX];
  info->err->format_message(info, message);
  jpegFail(s, message);
}
void jpegWarning(j_common_ptr, int) {}

// A progressive JPEG can repeat its scans until one costs minutes; libjpeg-turbo's own tools
// stop at 500. The monitor runs as each row is read, so it also stops a cancelled decode.
constexpr int kMaxJpegScans = 500;
void jpegProgress(j_common_ptr info) {
  JpegSession& s = sessionOf(info);
  if (s.cancel && s.cancel->cancelled()) {
    s.cancelled = true;
    jpegFail(s, "cancelled");
  }
  if (s.d.input_scan_number > kMaxJpegScans) jpegFail(s, ("more than " + std::to_string(kMaxJpegScans) + " progressive scans").c_str());
}

// libjpeg's own buffers, bounded by the image they decode: a progressive image keeps every
// coefficient, 2 bytes a sample (up to 8 a pixel with four components: 2 an RGBA8 byte), and
// the rest is rows and tables. Beyond it, the JPEG is refused.
constexpr uint64_t kJpegWorkingBytesPerImageByte = 3, kJpegWorkingBytes = 16 << 20;

struct JpegHeader {
  int width = 0, height = 0;
  bool cmyk = false;  // four channels (CMYK or YCCK), stored inverted as Adobe's files do
};

// Reads the header into `header` and, where `rgba` is given, decodes into it (`header`'s size on
// entry, 4 bytes a pixel; another size is refused before a row is written): RGB as RGBA, grey as
// grey RGB, CMYK as its channels (cmykToRgba turns them). Returns null, or the reason it failed.
// `memoryLimit` bounds libjpeg's own buffers. No C++ object lives in this function: an error
// longjmps back into it.
const char* jpegRead(const std::vector<uint8_t>& encoded, uint64_t memoryLimit, JpegHeader& header, uint8_t* rgba, JpegSession& s) {
  s.d.err = jpeg_std_error(&s.errors);
  s.errors.error_exit = jpegErrorExit;
  s.errors.emit_message = jpegWarning;
  s.progress.progress_monitor = jpegProgress;
  if (setjmp(s.jump)) {
    jpeg_destroy_decompress(&s.d);
    return s.message;
  }
  jpeg_create_decompress(&s.d);
  s.d.client_data = &s;
  s.d.mem->max_memory_to_use = static_cast<long>(std::clamp<uint64_t>(memoryLimit, 1, LONG_MAX));  // 0 would be none
  s.d.progress = &s.progress;
  jpeg_mem_src(&s.d, encoded.data(), static_cast<unsigned long>(encoded.size()));
  jpeg_read_header(&s.d, TRUE);
  const JpegHeader expected = header;
  header = {static_cast<int>(s.d.image_width), static_cast<int>(s.d.image_height), s.d.num_components == 4};
  if (rgba) {
    if (header.width != expected.width || header.height != expected.height) jpegFail(s, "its size changed between two reads");
    s.d.out_color_space = header.cmyk ? JCS_CMYK : JCS_EXT_RGBA;
    jpeg_start_decompress(&s.d);
    const size_t stride = size_t(s.d.output_width) * 4;
    while (s.d.output_scanline < s.d.output_height) {
      JSAMPROW row = rgba + s.d.output_scanline * stride;
      if (jpeg_read_scanlines(&s.d, &row, 1) != 1) jpegFail(s, "a row could not be read");  // a memory source never suspends
    }
    jpeg_finish_decompress(&s.d);
  }
  jpeg_destroy_decompress(&s.d);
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

Dimensions jpegDimensions(const std::vector<uint8_t>& encoded) {
  JpegSession s;
  JpegHeader header;
  if (encoded.size() > ULONG_MAX) return {std::nullopt, "it is too large"};
  if (const char* error = jpegRead(encoded, LONG_MAX, header, nullptr, s)) return {std::nullopt, error};
  return {std::pair{header.width, header.height}, ""};
}

void decodeJpeg(const std::vector<uint8_t>& encoded, const std::string& name, uint64_t memoryLimit, const Cancellation& cancel,
                DecodedImage& image) {
  JpegSession s;
  s.cancel = &cancel;
  JpegHeader header{image.width, image.height};
  if (const char* error = jpegRead(encoded, memoryLimit, header, image.rgba.data(), s)) {
    if (s.cancelled) throw Cancelled();
    throw notDecodable(name, error);
  }
  if (header.cmyk) cmykToRgba(image.rgba);
}

}  // namespace

namespace {

// A texture's header, read once: its codec and size, within `limits` and `budget`.
struct CheckedHeader {
  Codec codec;
  int width, height;
  uint64_t bytes;  // decoded, RGBA8
};

CheckedHeader checkedHeader(const std::vector<uint8_t>& encoded, const std::string& name, const TextureLimits& limits, uint64_t budget) {
  const std::optional<Codec> codec = codecOf(encoded);
  const Dimensions d = !codec ? Dimensions{} : *codec == Codec::Png ? pngDimensions(encoded) : jpegDimensions(encoded);
  if (!d.size || d.size->first <= 0 || d.size->second <= 0)
    throw InputError(name, "texture is not a PNG or JPEG image that can be decoded" + (d.why.empty() ? "" : ": " + d.why));
  const auto [w, h] = *d.size;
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
  return {*codec, w, h, bytes};
}

}  // namespace

std::pair<int, int> imageDimensions(const std::vector<uint8_t>& encoded, const std::string& name) {
  const CheckedHeader h = checkedHeader(encoded, name, {INT32_MAX, UINT64_MAX}, UINT64_MAX);
  return {h.width, h.height};
}

TextureHeader textureHeader(const std::vector<uint8_t>& encoded, const std::string& name, const TextureLimits& limits, uint64_t budget) {
  const CheckedHeader h = checkedHeader(encoded, name, limits, budget);
  return {h.width, h.height, h.bytes};
}

DecodedImage decodeImage(const std::vector<uint8_t>& encoded, const std::string& name, const TextureLimits& limits, uint64_t& budget,
                         const Cancellation& cancel) {
  const CheckedHeader h = checkedHeader(encoded, name, limits, budget);
  // Room for the mip chain after the image, which buildMipChain fills in place: reserved, not
  // touched, it costs no memory until then.
  DecodedImage image{h.width, h.height, {}};
  image.rgba.reserve(mipChainBytes(uint32_t(h.width), uint32_t(h.height)));
  image.rgba.resize(h.bytes);
  if (h.codec == Codec::Png)
    decodePng(encoded, name, image);
  else
    decodeJpeg(encoded, name, kJpegWorkingBytesPerImageByte * h.bytes + kJpegWorkingBytes, cancel, image);
  budget -= h.bytes;
  return image;
}

}  // namespace lucent
