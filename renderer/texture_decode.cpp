#include "texture_decode.h"

#include <memory>

#include <stb/stb_image.h>

#include "error.h"

namespace lucent {

std::pair<int, int> imageDimensions(const std::vector<uint8_t>& encoded, const std::string& name) {
  int w = 0, h = 0, comp = 0;
  if (encoded.empty() || encoded.size() > static_cast<size_t>(INT32_MAX) ||
      !stbi_info_from_memory(encoded.data(), static_cast<int>(encoded.size()), &w, &h, &comp))
    throw InputError(name, "texture is not a PNG or JPEG image that can be decoded");
  return {w, h};
}

DecodedImage decodeImage(const std::vector<uint8_t>& encoded, const std::string& name, const TextureLimits& limits,
                         uint64_t& budget) {
  const auto [w, h] = imageDimensions(encoded, name);
  if (w <= 0 || h <= 0 || w > limits.maxDimension || h > limits.maxDimension)
    throw InputError(name, "texture is " + std::to_string(w) + "x" + std::to_string(h) + "; at most " +
                               std::to_string(limits.maxDimension) + " pixels a side are allowed",
                     InputErrorKind::TooLarge);
  const uint64_t bytes = uint64_t(w) * uint64_t(h) * 4;
  if (bytes > budget)
    throw InputError(name, "decoding this " + std::to_string(w) + "x" + std::to_string(h) +
                               " texture would exceed the decoded texture limit of " + std::to_string(limits.maxDecodedBytes) + " bytes",
                     InputErrorKind::TooLarge);
  int dw = 0, dh = 0, comp = 0;
  std::unique_ptr<stbi_uc, decltype(&stbi_image_free)> pixels(
      stbi_load_from_memory(encoded.data(), static_cast<int>(encoded.size()), &dw, &dh, &comp, 4), &stbi_image_free);
  if (!pixels || dw != w || dh != h)
    throw InputError(name, std::string("texture could not be decoded: ") + (stbi_failure_reason() ? stbi_failure_reason() : "corrupt data"));
  budget -= bytes;
  DecodedImage image{w, h, {}};
  image.rgba.assign(pixels.get(), pixels.get() + bytes);
  return image;
}

}  // namespace lucent
