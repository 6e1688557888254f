#include "pipeline/scene_render.h"

#include <chrono>
#include "core/elapsed.h"

namespace lucent {

PreparedScene prepareScene(const SceneDescription& scene, const std::shared_ptr<const Model>& model, ThicknessBakes& bakes,
                           const Cancellation& cancel, const ThicknessBakes::Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  ResolvedScene resolved = resolveScene(scene, *model);
  PreparedScene out;
  out.resolveMs = msSince(start);
  out.baked = bakes.apply(model, std::move(resolved), cancel, progress);
  return out;
}

SceneRender renderScene(const SceneDescription& scene, const std::shared_ptr<const Model>& model, ThicknessBakes& bakes, Renderer& renderer,
                        const FileResolver& sceneFiles, const Cancellation& cancel) {
  SceneRender out{prepareScene(scene, model, bakes, cancel), {}};
  out.frame = renderer.render(out.baked.model, out.baked.scene, sceneFiles, cancel);
  return out;
}

}  // namespace lucent
