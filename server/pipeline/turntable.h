#pragma once
// Turntables (`lucent render --views N`, the service's ?views=N): N views of one render, the
// framing camera turned 360/N degrees about +Y between them at one distance, written as N
// images, an animated WebP or one contact sheet (interfaces.md).
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "image/rendered_image.h"
#include "scene/scene_description.h"

namespace lucent {

enum class ViewsAs { Images, Animation, Sheet };

// --views-as's and ?views-as's names.
inline const std::map<std::string, ViewsAs> kViewsAsNames = {
    {"images", ViewsAs::Images}, {"animation", ViewsAs::Animation}, {"sheet", ViewsAs::Sheet}};

// How long an animation shows each view: a turn of 36 views in 3.6 s.
inline constexpr int kTurntableFrameMs = 100;

// View `view` of `views`: the scene's framing camera turned 360 view / views degrees from its
// azimuth, framed alike at every azimuth (camera.frame.turntable). InputError at `where` for
// a camera that is explicit or the glTF's.
void turnView(SceneDescription& scene, int view, int views, const std::string& where);

// Before the views are rendered, that they can be written as one file: an animation's output is
// WebP, the file holds no more than `maxPixels` (a sheet's empty cells counted) and a WebP sheet
// no more than 16383 a side. InputError at `where`.
void checkAssembly(const OutputDescription& output, int views, ViewsAs as, int64_t maxPixels, const std::string& where);

// The views as one file's bytes (checkAssembly passed): an animated WebP, or a contact sheet
// in the output's format.
std::vector<uint8_t> assembledViews(const std::vector<RenderedImage>& views, const OutputDescription& output, ViewsAs as);

// The views of one render as they arrive, in any order, written as one file when the last does.
class ViewAssembly {
 public:
  ViewAssembly(ViewsAs as, int views) : as_(as), views_(static_cast<size_t>(views)) {}
  // Keeps view `view`; once every view is kept, writes the file to `path` (atomically), lets
  // the views go and returns true.
  bool add(int view, RenderedImage image, const OutputDescription& output, const std::string& path);

 private:
  std::mutex mutex_;
  ViewsAs as_;
  std::vector<RenderedImage> views_;
  size_t kept_ = 0;
};

}  // namespace lucent
