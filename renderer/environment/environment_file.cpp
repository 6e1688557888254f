#include "environment/environment_file.h"

#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

#include "core/error.h"
#include "image/image_codec.h"

namespace lucent {
namespace {

void checkSize(int width, int height, const std::string& name) {
  if (width <= 0 || height <= 0 || width > kMaxEnvironmentWidth || height > kMaxEnvironmentWidth / 2)
    throw InputError(name,
                     "environment is " + std::to_string(width) + "x" + std::to_string(height) + "; at most " +
                         std::to_string(kMaxEnvironmentWidth) + "x" + std::to_string(kMaxEnvironmentWidth / 2) + " pixels are allowed",
                     InputErrorKind::TooLarge);
}

// `rgb`, width x height x 3 floats, into an EquirectImage; a negative or non-finite texel refuses it.
EquirectImage fromRgb(const float* rgb, int width, int height, const std::string& name) {
  EquirectImage image = makeEquirect(width, height);
  for (size_t i = 0; i < image.texels.size(); ++i) {
    const glm::vec3 t(rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]);
    if (!std::isfinite(t.r + t.g + t.b) || glm::any(glm::lessThan(t, glm::vec3(0))))
      throw InputError(name, "environment texel " + std::to_string(i % width) + "," + std::to_string(i / width) +
                                 " is negative or not finite; radiance must be finite and >= 0");
    image.texels[i] = glm::min(t, glm::vec3(kMaxEnvironmentRadiance));
  }
  return image;
}

struct DecodeTarget {
  std::vector<float> rgb;
  int width = 0, height = 0;
  const Cancellation* cancel;
};

// Both formats through OpenImageIO (image_codec.h). Not stb_image for .hdr: its RLE loop does not
// advance at the end of the data, so a 55-byte truncated file decoded forever while holding the
// renderer; OpenImageIO's Radiance reader refuses a run past the scanline or the file.
EquirectImage decode(const char* format, const std::vector<uint8_t>& bytes, const std::string& name, const Cancellation& cancel) {
  DecodeTarget target{{}, 0, 0, &cancel};
  // Told the size before any pixel is decoded; refuses (null) a map over the limit.
  auto allocate = [](void* context, int width, int height) -> float* {
    auto* t = static_cast<DecodeTarget*>(context);
    t->width = width;
    t->height = height;
    if (width <= 0 || height <= 0 || width > kMaxEnvironmentWidth || height > kMaxEnvironmentWidth / 2) return nullptr;
    t->rgb.assign(size_t(width) * height * 3, 0.0f);
    return t->rgb.data();
  };
  auto cancelled = [](void* context) { return static_cast<DecodeTarget*>(context)->cancel->cancelled(); };
  const ImageReadRequest request{format, bytes.data(), bytes.size(), allocate, cancelled, &target};
  char error[512] = "";
  const bool read = imageReader()(&request, error, sizeof error);
  cancel.check();
  if (target.width != 0 || target.height != 0) checkSize(target.width, target.height, name);
  if (!read) throw InputError(name, std::string("environment could not be decoded: ") + error);
  return fromRgb(target.rgb.data(), target.width, target.height, name);
}

}  // namespace

EquirectImage decodeEnvironmentFile(const std::vector<uint8_t>& bytes, const std::string& name, const Cancellation& cancel) {
  static const uint8_t exrMagic[4] = {0x76, 0x2f, 0x31, 0x01};
  if (bytes.size() >= 4 && std::memcmp(bytes.data(), exrMagic, 4) == 0) return decode("exr", bytes, name, cancel);
  if (bytes.size() >= 2 && bytes[0] == '#' && bytes[1] == '?') return decode("hdr", bytes, name, cancel);
  throw InputError(name, "environment is neither a Radiance .hdr nor an OpenEXR image");
}

}  // namespace lucent
