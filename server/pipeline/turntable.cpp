#include "pipeline/turntable.h"

#include <algorithm>
#include <cmath>
#include <variant>

#include "core/error.h"
#include "core/invariant.h"
#include "image/image_output.h"

namespace lucent {

void turnView(SceneDescription& scene, int view, int views, const std::string& where) {
  auto* frame = std::get_if<FramingCamera>(&scene.camera);
  if (!frame) throw InputError(where, "turns the framing camera: this scene's camera is explicit or the glTF's");
  frame->azimuth = std::fmod(frame->azimuth + 360.0 * view / views, 360.0);
  frame->turntable = true;
}

void checkAssembly(const OutputDescription& output, int views, ViewsAs as, int64_t maxPixels, const std::string& where) {
  LUCENT_CHECK(as != ViewsAs::Images, "images are written one by one");
  const ImageFormat format = output.resolvedFormat();
  if (as == ViewsAs::Animation && format != ImageFormat::Webp)
    throw InputError(where, std::string("an animation is an animated WebP, not ") + formatName(format) +
                                ": name the output .webp or ask for format webp");
  const SheetCells cells = as == ViewsAs::Sheet ? sheetCells(views) : SheetCells{1, views};
  const int64_t width = int64_t(cells.columns) * output.width, height = int64_t(cells.rows) * output.height;
  const int64_t pixels = as == ViewsAs::Sheet ? width * height : int64_t(views) * output.width * output.height;
  if (pixels > maxPixels)
    throw InputError(where,
                     std::to_string(views) + " views of " + std::to_string(output.width) + "x" + std::to_string(output.height) + " are " +
                         std::to_string(pixels) + " pixels; an animation or a sheet holds at most " + std::to_string(maxPixels),
                     InputErrorKind::TooLarge);
  if (as == ViewsAs::Sheet && format == ImageFormat::Webp && std::max(width, height) > 16383)
    throw InputError(where,
                     "a WebP sheet of " + std::to_string(views) + " views is " + std::to_string(width) + "x" + std::to_string(height) +
                         "; WebP holds 16383 pixels a side",
                     InputErrorKind::TooLarge);
}

std::vector<uint8_t> assembledViews(const std::vector<RenderedImage>& views, const OutputDescription& output, ViewsAs as) {
  LUCENT_CHECK(as != ViewsAs::Images, "images are written one by one");
  return as == ViewsAs::Sheet ? encodeImage(contactSheet(views), output.encoding())
                              : encodeAnimation(views, output.encoding(), kTurntableFrameMs);
}

bool ViewAssembly::add(int view, RenderedImage image, const OutputDescription& output, const std::string& path) {
  std::lock_guard lock(mutex_);
  LUCENT_CHECK(view >= 0 && size_t(view) < views_.size() && views_[view].rgba.empty(), "each view arrives once");
  views_[view] = std::move(image);
  if (++kept_ < views_.size()) return false;
  writeFileAtomically(path, assembledViews(views_, output, as_));
  views_ = {};
  return true;
}

}  // namespace lucent
