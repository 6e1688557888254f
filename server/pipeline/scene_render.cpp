#include "pipeline/scene_render.h"

#include <chrono>

#include "core/elapsed.h"

namespace lucent {

BakedScene bakeScene(const SceneDescription& scene, const std::shared_ptr<const Model>& model, ThicknessBakes& bakes,
                     const Cancellation& cancel, const ThicknessBakes::Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  ResolvedScene resolved = resolveScene(scene, *model);
  const double resolveMs = msSince(start);
  BakedScene baked = bakes.apply(model, std::move(resolved), cancel, progress);
  baked.resolveMs = resolveMs;
  return baked;
}

RenderedScene renderScene(const SceneDescription& scene, const std::shared_ptr<const Model>& model, ThicknessBakes& bakes,
                          Renderer& renderer, const FileResolver& sceneFiles, const Cancellation& cancel, const RenderProgress& progress) {
  RenderedScene out{bakeScene(scene, model, bakes, cancel, progress.baking), {}};
  if (progress.drawing) progress.drawing();
  out.frame = renderer.render(out.baked.model, out.baked.scene, sceneFiles, cancel);
  return out;
}

}  // namespace lucent
