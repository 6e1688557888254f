#pragma once
// Renderer: the long-lived object that renders many scenes. It owns the Vulkan device, the
// pipelines (one variant per light count, translucency on/off, AOVs on/off, tone map and
// anti-aliasing, each compiled on first use) and the samplers; it keeps each Model's
// GpuScene so that re-rendering a model uploads nothing.
//
// A frame: G-buffer pass (opaque and masked surfaces) -> lighting pass (tile classification +
// light culling, compute; without SSAA or blended surfaces it also exposes, tone-maps and
// encodes) -> forward pass (blended surfaces, back to front) -> resolve and/or FXAA ->
// read-back, each pass a type of its own (gbuffer_pass.h, lighting_pass.h, forward_pass.h,
// post_pass.h, readback.h). A frame that changes only what the lighting reads takes the
// G-buffer the last frame of its shape drew, and the shadow maps the last frame drew
// (frame_reuse.h): a re-shade.
//
// No Vulkan header: what callers need of the device (its name, the validation layer's
// messages) are plain functions, so that the pipeline, the service and the tools compile
// without Vulkan-Hpp.
#include <memory>
#include <string>
#include <vector>

#include "core/cancellation.h"
#include "core/error.h"
#include "core/file_resolver.h"
#include "gpu/device_choice.h"
#include "gpu/render_stats.h"
#include "image/rendered_image.h"
#include "image/texture_decode.h"
#include "scene/resolved_scene.h"

namespace lucent {

struct RendererOptions {
  VulkanOptions vulkan;
  size_t gpuSceneCacheEntries = 8;
  TextureLimits textureLimits;
  // Re-shading: a frame takes the kept G-buffer and shadow maps where it would draw the same
  // (frame_reuse.h). Off, every frame draws every pass (bench/render_bench times them).
  bool reuseFrames = true;
};

// A rendered frame: its pixels, and what making them cost.
struct RenderedFrame : RenderedImage {
  RenderStats stats;
  Warnings warnings;  // what the frame drew otherwise than its scene asks (`lucent render` says them)
};

// The targets of the last frames are kept, one set a shape, while their internal pixels
// together are at most this many: a frame of a kept shape takes them, and re-shades their
// G-buffer where it would draw the same (frame_reuse.h); a larger frame frees them when done
// (limits.md).
inline constexpr uint64_t kKeptTargetPixels = 2048 * 2048;

class Renderer {
 public:
  explicit Renderer(const RendererOptions& options = {});
  ~Renderer();

  // `sceneFiles` supplies the textures a scene names, thickness maps and replaced material
  // textures (the scene's directory for the CLI, the uploaded parts for the service). Throws
  // InputError for what cannot be rendered, Cancelled when `cancel` fires before the frame is
  // submitted (a submitted frame finishes).
  RenderedFrame render(const std::shared_ptr<const Model>& model, const ResolvedScene& scene, const FileResolver& sceneFiles,
                       const Cancellation& cancel = Cancellation::none());

  // The device it renders on, as the driver names it.
  const std::string& deviceName() const;
  // What the validation layer said (VulkanOptions::validation), in order, and how many times.
  std::vector<std::string> validationMessages() const;
  uint32_t validationMessageCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lucent
