#include "turntable.h"

#include <cmath>
#include <variant>

#include "core/error.h"
#include "core/invariant.h"
#include "image/image_output.h"

namespace lucent {

std::optional<ViewsAs> viewsAsFromName(const std::string& name) {
  if (name == "images") return ViewsAs::Images;
  if (name == "animation") return ViewsAs::Animation;
  if (name == "sheet") return ViewsAs::Sheet;
  return std::nullopt;
}

void turnView(SceneDescription& scene, int view, int views, const std::string& where) {
  auto* frame = std::get_if<FramingCamera>(&scene.camera);
  if (!frame) throw InputError(where, "turns the framing camera: this scene's camera is explicit or the glTF's");
  frame->azimuth = std::fmod(frame->azimuth + 360.0 * view / views, 360.0);
  frame->turntable = true;
}

void checkAssembledPixels(const OutputDescription& output, int views, int64_t maxPixels, const std::string& where) {
  const int64_t pixels = int64_t(views) * output.width * output.height;
  if (pixels > maxPixels)
    throw InputError(where,
                     std::to_string(views) + " views of " + std::to_string(output.width) + "x" + std::to_string(output.height) + " are " +
                         std::to_string(pixels) + " pixels; an animation or a sheet holds at most " + std::to_string(maxPixels),
                     InputErrorKind::TooLarge);
}

std::vector<uint8_t> assembledViews(const std::vector<RenderedImage>& views, const OutputDescription& output, ViewsAs as,
                                    const std::string& where) {
  LUCENT_CHECK(as != ViewsAs::Images, "images are written one by one");
  if (as == ViewsAs::Sheet) return encodeImage(contactSheet(views), output);
  if (output.resolvedFormat() != ImageFormat::Webp)
    throw InputError(where, std::string("an animation is an animated WebP, not ") + formatName(output.resolvedFormat()) +
                                ": name the output .webp or ask for format webp");
  return encodeAnimation(views, output, kTurntableFrameMs);
}

bool ViewAssembly::add(int view, const RenderedImage& image, const OutputDescription& output, const std::string& path) {
  std::lock_guard lock(mutex_);
  LUCENT_CHECK(view >= 0 && size_t(view) < views_.size() && views_[view].rgba.empty(), "each view arrives once");
  views_[view] = image;
  if (++kept_ < views_.size()) return false;
  writeFileAtomically(path, assembledViews(views_, output, as_, "--views-as"));
  views_.clear();
  return true;
}

}  // namespace lucent
