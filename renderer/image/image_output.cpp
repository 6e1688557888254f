#include "image/image_output.h"

#include "core/invariant.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <unistd.h>

#include "image/image_codec.h"
#include "image/png_encoder.h"
#include "image/srgb.h"
#include "image/webp_encoder.h"

namespace lucent {
namespace {

struct Layout {
  std::vector<std::string> channels;
  const float* pixels = nullptr;  // interleaved: the image's own, or `arranged`
  std::vector<float> arranged;    // where channels had to be added, composited or clamped
};

// Beauty channels, then every AOV's. JPEG has no alpha: it gets RGB composited over white, in
// linear light, so that the default transparent background is the white page a thumbnail
// grid shows, not black (an opaque background is itself).
Layout layout(const RenderedImage& image, const EncodeOptions& options) {
  const ImageFormat format = options.format;
  const size_t n = size_t(image.width) * image.height;
  Layout l;
  if (format == ImageFormat::Jpeg) {
    l.channels = {"R", "G", "B"};
    l.arranged.resize(n * 3);
    for (size_t p = 0; p < n; ++p)
      for (int c = 0; c < 3; ++c) {
        const float alpha = image.rgba[p * 4 + 3];
        l.arranged[p * 3 + c] = srgbEncode(srgbDecode(image.rgba[p * 4 + c]) * alpha + (1.0f - alpha));
      }
    l.pixels = l.arranged.data();
    return l;
  }
  l.channels = {"R", "G", "B", "A"};
  const bool halfExr = format == ImageFormat::Exr && options.bitDepth == 16;
  if (image.aovs.empty() && !halfExr) {
    l.pixels = image.rgba.data();  // RGBA as rendered: no copy
    return l;
  }
  for (const auto& [aov, data] : image.aovs) {
    if (aov == Aov::Depth)
      l.channels.push_back("depth.Z");
    else
      for (const char* c : {".R", ".G", ".B"}) l.channels.push_back(std::string(aovName(aov)) + c);
  }
  const size_t stride = l.channels.size();
  l.arranged.resize(n * stride);
  for (size_t p = 0; p < n; ++p) {
    float* dst = &l.arranged[p * stride];
    for (int c = 0; c < 4; ++c) *dst++ = image.rgba[p * 4 + c];
    for (const auto& [aov, data] : image.aovs)
      for (int c = 0; c < (aov == Aov::Depth ? 1 : 3); ++c) *dst++ = data[p * 4 + c];
  }
  if (halfExr)
    for (float& v : l.arranged) v = std::clamp(v, -65504.0f, 65504.0f);  // half has no larger finite value
  l.pixels = l.arranged.data();
  return l;
}

struct Encoding {
  ImageFormat format = ImageFormat::Png;
  int bitDepth = 8, quality = 90;
  bool straightAlpha = false;
  bool linear = false;  // a data map, not a picture: tagged linear, not sRGB
};

// PNG and WebP in process (png_encoder.h, webp_encoder.h); JPEG and EXR through the
// OpenImageIO module.
std::vector<uint8_t> encode(const Layout& l, int width, int height, const Encoding& e) {
  const int channels = static_cast<int>(l.channels.size());
  if (e.format == ImageFormat::Png) return encodePng({l.pixels, width, height, channels, e.bitDepth, e.linear});
  if (e.format == ImageFormat::Webp) return encodeWebp({l.pixels, width, height, channels, e.quality});
  std::vector<const char*> names;
  for (const std::string& c : l.channels) names.push_back(c.c_str());
  std::vector<uint8_t> bytes;
  const ImageWriteRequest request{
      e.format == ImageFormat::Exr ? "openexr" : formatName(e.format),
      width,
      height,
      static_cast<int>(names.size()),
      names.data(),
      l.pixels,
      e.bitDepth,
      e.quality,
      e.straightAlpha,
      e.linear,
      [](void* context, const unsigned char* data, size_t size) { static_cast<std::vector<uint8_t>*>(context)->assign(data, data + size); },
      &bytes};
  char error[1024];
  if (!imageWriter()(&request, error, sizeof error)) throw std::runtime_error(error);
  return bytes;
}

// A map's values, channel after channel (`channels` 1: grey, 3: R G B), as pixels.
Layout mapLayout(const std::vector<float>& values, int channels) {
  if (channels == 1) return {{"Y"}, values.data(), {}};
  Layout l{{"R", "G", "B"}, nullptr, std::vector<float>(values.size())};
  const size_t texels = values.size() / 3;
  for (size_t i = 0; i < texels; ++i)
    for (size_t c = 0; c < 3; ++c) l.arranged[3 * i + c] = values[c * texels + i];
  l.pixels = l.arranged.data();
  return l;
}

std::string temporaryBeside(const std::string& path) {
  const std::filesystem::path p(path);
  return (p.parent_path() / ("." + p.filename().string() + ".partial-" + std::to_string(::getpid()))).string();
}

}  // namespace

std::vector<uint8_t> encodeAnimation(const std::vector<RenderedImage>& views, const EncodeOptions& options, int frameMs) {
  LUCENT_CHECK(options.format == ImageFormat::Webp, "an animation is an animated WebP");
  std::vector<Layout> layouts;
  std::vector<WebpPixels> frames;
  for (const RenderedImage& view : views) {
    layouts.push_back(layout(view, options));
    frames.push_back({layouts.back().pixels, view.width, view.height, 4, options.quality});
  }
  return encodeWebpAnimation(frames, frameMs);
}

SheetCells sheetCells(int views) {
  const int columns = static_cast<int>(std::ceil(std::sqrt(double(views))));
  return {columns, (views + columns - 1) / columns};
}

RenderedImage contactSheet(const std::vector<RenderedImage>& views) {
  LUCENT_CHECK(!views.empty(), "a contact sheet has a view");
  const int w = views[0].width, h = views[0].height, n = static_cast<int>(views.size());
  const SheetCells cells = sheetCells(n);  // not a structured binding: clang 14 cannot capture one
  const int columns = cells.columns, rows = cells.rows;
  RenderedImage sheet{w * columns, h * rows, std::vector<float>(size_t(w) * columns * h * rows * 4, 0.0f), {}};
  for (const auto& [aov, data] : views[0].aovs) sheet.aovs.emplace_back(aov, std::vector<float>(sheet.rgba.size(), 0.0f));
  // Row y of view v's layer `from` into the sheet's `to`.
  auto place = [&](int v, const std::vector<float>& from, std::vector<float>& to) {
    const size_t x0 = size_t(v % columns) * w, y0 = size_t(v / columns) * h;
    for (int y = 0; y < h; ++y) std::copy_n(&from[size_t(y) * w * 4], size_t(w) * 4, &to[((y0 + y) * sheet.width + x0) * 4]);
  };
  for (int v = 0; v < n; ++v) {
    LUCENT_CHECK(views[v].width == w && views[v].height == h && views[v].aovs.size() == sheet.aovs.size(), "a sheet's views are alike");
    place(v, views[v].rgba, sheet.rgba);
    for (size_t a = 0; a < sheet.aovs.size(); ++a) place(v, views[v].aovs[a].second, sheet.aovs[a].second);
  }
  return sheet;
}

std::vector<uint8_t> encodeImage(const RenderedImage& image, const EncodeOptions& options) {
  return encode(layout(image, options), image.width, image.height,
                {options.format, options.bitDepth, options.quality, options.format != ImageFormat::Jpeg});
}

std::vector<uint8_t> encodeMap(const std::vector<float>& values, int resolution, ImageFormat format, int bitDepth, int channels) {
  LUCENT_CHECK((channels == 1 || channels == 3) && values.size() == size_t(resolution) * resolution * channels,
               "a map of " + std::to_string(values.size()) + " values is not " + std::to_string(channels) + " channels of " +
                   std::to_string(resolution) + "^2");
  return encode(mapLayout(values, channels), resolution, resolution, {format, bitDepth, 90, false, true});
}

void writeFileAtomically(const std::string& path, const std::vector<uint8_t>& bytes) {
  const std::string partial = temporaryBeside(path);
  try {
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
    std::filesystem::rename(partial, path);
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(partial, ec);
    throw;
  }
}

void writeImage(const RenderedImage& image, const EncodeOptions& options, const std::string& path) {
  writeFileAtomically(path, encodeImage(image, options));
}

}  // namespace lucent
