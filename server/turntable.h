#pragma once
// Turntables (`lucent render --views N`, the service's ?views=N): N views of one render, the
// framing camera turned 360/N degrees about +Y between them at one distance, written as N
// images, an animated WebP or one contact sheet (interfaces.md).
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "image/rendered_image.h"
#include "scene/scene_description.h"

namespace lucent {

enum class ViewsAs { Images, Animation, Sheet };

// "images", "animation" or "sheet"; nullopt for any other name.
std::optional<ViewsAs> viewsAsFromName(const std::string& name);

// How long an animation shows each view: a turn of 36 views in 3.6 s.
inline constexpr int kTurntableFrameMs = 100;

// View `view` of `views`: the scene's framing camera turned 360 view / views degrees from its
// azimuth, framed alike at every azimuth (camera.frame.turntable). InputError at `where` for
// a camera that is explicit or the glTF's.
void turnView(SceneDescription& scene, int view, int views, const std::string& where);

// Views written as one file hold no more pixels in all than `maxPixels`: InputError at `where`.
void checkAssembledPixels(const OutputDescription& output, int views, int64_t maxPixels, const std::string& where);

// The views as one file's bytes: an animated WebP (the output's format must be WebP:
// InputError at `where` otherwise), or a contact sheet in the output's format.
std::vector<uint8_t> assembledViews(const std::vector<RenderedImage>& views, const OutputDescription& output, ViewsAs as,
                                    const std::string& where);

// The views of one render as they arrive, in any order, written as one file when the last does.
class ViewAssembly {
 public:
  ViewAssembly(ViewsAs as, int views) : as_(as), views_(static_cast<size_t>(views)) {}
  // Keeps view `view`; once every view is kept, writes the file to `path` (atomically) and
  // returns true.
  bool add(int view, const RenderedImage& image, const OutputDescription& output, const std::string& path);

 private:
  std::mutex mutex_;
  ViewsAs as_;
  std::vector<RenderedImage> views_;
  size_t kept_ = 0;
};

}  // namespace lucent
