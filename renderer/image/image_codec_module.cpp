// liblucent_image_codec.so: every image lucent writes but PNG and WebP (png_encoder.h,
// webp_encoder.h), and the environment maps it reads (.exr and .hdr), go through OpenImageIO here. Display formats are quantised before
// OpenImageIO sees them (quantise.h).
#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "image/image_codec.h"
#include "image/quantise.h"

namespace {

using lucent::ImageReadRequest;
using lucent::ImageWriteRequest;
using lucent::quantised;

OIIO::TypeDesc fileType(const ImageWriteRequest& r) {
  const std::string plugin = r.plugin;
  if (plugin == "openexr") return r.bitDepth == 16 ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::FLOAT;
  return OIIO::TypeDesc::UINT8;
}

bool writePixels(OIIO::ImageOutput& out, const ImageWriteRequest& r, OIIO::TypeDesc type) {
  const size_t count = size_t(r.width) * r.height * r.channelCount;
  if (type == OIIO::TypeDesc::UINT8) return out.write_image(OIIO::TypeDesc::UINT8, quantised<uint8_t>(r.pixels, count).data());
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

extern "C" __attribute__((visibility("default"))) bool lucent_read_image(const ImageReadRequest* r, char* error, size_t errorSize) {
  // The reader of the format asked for, and no other: open() by a file name would try every
  // reader OpenImageIO has on bytes its own reader refused.
  OIIO::Filesystem::IOMemReader memory(r->bytes, r->size);
  auto in = OIIO::ImageInput::create(r->format);
  OIIO::ImageSpec opened;
  if (!in || !in->set_ioproxy(&memory) || !in->open(std::string("memory.") + r->format, opened))
    return fail(error, errorSize, in ? in->geterror() : OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  float* pixels = r->allocate(r->context, spec.width, spec.height);
  if (!pixels) return fail(error, errorSize, "refused by its size");
  const int channels = std::min(spec.nchannels, 3);
  // OpenImageIO's progress callback stops the read when it returns true.
  const auto stop = [](void* request, float) {
    const auto* q = static_cast<const ImageReadRequest*>(request);
    return q->cancelled && q->cancelled(q->context);
  };
  if (channels < 1 || !in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, pixels, 3 * sizeof(float), OIIO::AutoStride,
                                      OIIO::AutoStride, stop, const_cast<ImageReadRequest*>(r)))
    return fail(error, errorSize, stop(const_cast<ImageReadRequest*>(r), 0) ? "cancelled" : in->geterror());
  const size_t count = size_t(spec.width) * spec.height;
  for (size_t i = 0; i < count; ++i)
    for (int c = channels; c < 3; ++c) pixels[3 * i + c] = pixels[3 * i + (channels == 1 ? 0 : c - 1)];
  return true;
}
