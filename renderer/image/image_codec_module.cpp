// liblucent_image_codec.so: every image lucent writes goes through OpenImageIO here.
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "image/image_codec.h"

namespace {

using lucent::ImageWriteRequest;

OIIO::TypeDesc fileType(const ImageWriteRequest& r) {
  const std::string plugin = r.plugin;
  if (plugin == "openexr") return r.bitDepth == 16 ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT;
  if (plugin == "png" && r.bitDepth == 16) return OIIO::TypeDesc::UINT16;
  return OIIO::TypeDesc::UINT8;
}

// Display formats are quantised here to the file's depth, rounding to nearest (NaN to 0):
// OpenImageIO's own float conversion costs three times the PNG encode itself (6.6 against
// 2.1 ms at 512^2). Float files are written as they are.
template <typename T>
std::vector<T> quantised(const float* values, size_t count) {
  constexpr float top = static_cast<float>(std::numeric_limits<T>::max());
  std::vector<T> out(count);
  for (size_t i = 0; i < count; ++i) {
    const float v = values[i] > 0.0f ? (values[i] < 1.0f ? values[i] : 1.0f) : 0.0f;
    out[i] = static_cast<T>(v * top + 0.5f);
  }
  return out;
}

bool writePixels(OIIO::ImageOutput& out, const ImageWriteRequest& r, OIIO::TypeDesc type) {
  const size_t count = size_t(r.width) * r.height * r.channelCount;
  if (type == OIIO::TypeDesc::UINT8) return out.write_image(OIIO::TypeDesc::UINT8, quantised<uint8_t>(r.pixels, count).data());
  if (type == OIIO::TypeDesc::UINT16) return out.write_image(OIIO::TypeDesc::UINT16, quantised<uint16_t>(r.pixels, count).data());
  return out.write_image(OIIO::TypeDesc::FLOAT, r.pixels);
}

bool fail(char* error, size_t size, const std::string& message) {
  std::strncpy(error, message.c_str(), size - 1);
  error[size - 1] = '\0';
  return false;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) bool lucent_write_image(const ImageWriteRequest* r, char* error, size_t errorSize) {
  auto out = OIIO::ImageOutput::create(r->plugin);
  if (!out) return fail(error, errorSize, std::string("OpenImageIO has no ") + r->plugin + " writer: " + OIIO::geterror());
  const OIIO::TypeDesc type = fileType(*r);
  OIIO::ImageSpec spec(r->width, r->height, r->channelCount, type);
  spec.channelnames.assign(r->channelNames, r->channelNames + r->channelCount);
  spec.alpha_channel = r->straightAlpha ? 3 : -1;
  if (r->straightAlpha) spec.attribute("oiio:UnassociatedAlpha", 1);  // straight alpha, as computed
  spec.attribute("Software", "lucent");
  if (r->linear) spec.attribute("oiio:ColorSpace", "Linear");
  const std::string plugin = r->plugin;
  if (plugin == "png") {
    // zlib level 1 with the UP filter: about 6x faster than libpng's defaults, and smaller.
    spec.attribute("png:compressionLevel", 1);
    spec.attribute("png:filter", 0x20);
  }
  if (plugin == "jpeg" || plugin == "webp") spec.attribute("CompressionQuality", r->quality);
  if (plugin == "openexr") spec.attribute("compression", "zip");
  std::vector<unsigned char> encoded;
  OIIO::Filesystem::IOVecOutput memory(encoded);
  out->set_ioproxy(&memory);
  if (!out->open(std::string("memory.") + r->plugin, spec) || !writePixels(*out, *r, type) || !out->close())
    return fail(error, errorSize, std::string("cannot encode the ") + r->plugin + " image: " + out->geterror());
  r->deliver(r->context, encoded.data(), encoded.size());
  return true;
}
