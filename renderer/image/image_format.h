#pragma once
// What an encoded image is, below the scene that asks for one: its file format (and the file
// extensions and media types that name it), the render passes (AOVs) a layered file holds, and
// the options an encoder takes. The scene's output (scene/scene_description.h) resolves to
// these; the glTF and environment layers read them without seeing the scene format.
#include <optional>
#include <string>

namespace lucent {

enum class ImageFormat { Png, Jpeg, Webp, Exr };

// "png", "jpeg" (or "jpg"), "webp", "exr"; nothing for another name.
std::optional<ImageFormat> formatFromName(const std::string& name);
// Format named by a file extension (".png", ".exr", ...), if any.
std::optional<ImageFormat> formatFromExtension(const std::string& path);
const char* formatName(ImageFormat format);
const char* mimeType(ImageFormat format);

enum class Aov { Albedo, Normal, Position, Depth, Thickness, Translucency, Direct, Ambient, Emission };
inline constexpr int kAovCount = 9;
const char* aovName(Aov aov);
// An input shown as its value (albedo, normal, thickness), not as light: no exposure, no tone map.
bool isDataLayer(Aov layer);

// How an encoder writes: the format, bits a channel (8 or 16 for PNG, 8 for JPEG and WebP, 16
// or 32 for EXR) and the lossy formats' quality (1-100).
struct EncodeOptions {
  ImageFormat format = ImageFormat::Png;
  int bitDepth = 8;
  int quality = 90;
};

}  // namespace lucent
