#include "image/image_format.h"

#include <cctype>

namespace lucent {

std::optional<ImageFormat> formatFromName(const std::string& name) {
  if (name == "png") return ImageFormat::Png;
  if (name == "jpeg" || name == "jpg") return ImageFormat::Jpeg;
  if (name == "webp") return ImageFormat::Webp;
  if (name == "exr") return ImageFormat::Exr;
  return std::nullopt;
}

std::optional<ImageFormat> formatFromExtension(const std::string& path) {
  size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || path.find('/', dot) != std::string::npos) return std::nullopt;
  std::string ext = path.substr(dot + 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return formatFromName(ext);
}

const char* formatName(ImageFormat format) {
  switch (format) {
    case ImageFormat::Png: return "png";
    case ImageFormat::Jpeg: return "jpeg";
    case ImageFormat::Webp: return "webp";
    case ImageFormat::Exr: return "exr";
  }
  return "png";
}

const char* mimeType(ImageFormat format) {
  switch (format) {
    case ImageFormat::Png: return "image/png";
    case ImageFormat::Jpeg: return "image/jpeg";
    case ImageFormat::Webp: return "image/webp";
    case ImageFormat::Exr: return "image/x-exr";
  }
  return "application/octet-stream";
}

bool isDataLayer(Aov layer) { return layer == Aov::Albedo || layer == Aov::Normal || layer == Aov::Thickness; }

const char* aovName(Aov aov) {
  static const char* names[kAovCount] = {"albedo",       "normal", "position", "depth",   "thickness",
                                         "translucency", "direct", "ambient",  "emission"};
  return names[static_cast<int>(aov)];
}

}  // namespace lucent
