#pragma once
// The steps every render takes once its scene is parsed and its model loaded, the same for
// `lucent render` and the service: the scene resolved against the model, the thickness baked
// for the materials that need it, the frame rendered. Encoding is the caller's (a file, or
// the bytes of a response). A batch runs the two halves on different threads: bakeScene
// (resolve and bake, on the CPU) for the next scene while the renderer draws this one. The
// stages' results are named by one word each: Loaded (LoadedRequest, render_request.h; the
// service's RenderService::Loaded), Baked (BakedScene, thickness_bakes.h), Rendered.
#include <functional>
#include <memory>

#include "core/cancellation.h"
#include "core/file_resolver.h"
#include "gpu/renderer.h"
#include "pipeline/thickness_bakes.h"
#include "scene/scene_description.h"

namespace lucent {

struct RenderedScene {
  BakedScene baked;  // what was baked, and the model and scene the frame is made from
  RenderedFrame frame;
};

// The scene resolved against the model (its time in BakedScene::resolveMs), then baked.
BakedScene bakeScene(const SceneDescription& scene, const std::shared_ptr<const Model>& model, ThicknessBakes& bakes,
                     const Cancellation& cancel = Cancellation::none(), const ThicknessBakes::Progress& progress = {});

// What renderScene tells as it goes: each bake's progress (from the baker's threads), then
// that the frame is being drawn. Either may be empty.
struct RenderProgress {
  ThicknessBakes::Progress baking;
  std::function<void()> drawing;
};

RenderedScene renderScene(const SceneDescription& scene, const std::shared_ptr<const Model>& model, ThicknessBakes& bakes,
                          Renderer& renderer, const FileResolver& sceneFiles, const Cancellation& cancel = Cancellation::none(),
                          const RenderProgress& progress = {});

}  // namespace lucent
