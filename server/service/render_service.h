#pragma once
// RenderService: what `lucent serve` does for a request, apart from HTTP. A Renderer for
// each worker (renderer_pool.h), one bake step with its disk cache, one model cache. A request arrives as a scene (or none: a bare model)
// and its uploaded files, and leaves as encoded bytes with the time of each stage.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gltf/gltf_loader.h"
#include "gpu/renderer.h"
#include "pipeline/thickness_bakes.h"
#include "service/job_progress.h"
#include "service/metrics.h"
#include "service/model_cache.h"
#include "service/model_store.h"
#include "service/renderer_pool.h"
#include "service/service_request.h"
#include "service/uploaded_files.h"

namespace lucent {

struct ServiceOptions {
  ServiceLimits limits;
  std::string cacheDir;                     // bake cache and Mesa's shader cache live below it
  uint64_t modelCacheBytes = 1ull << 30;    // 0 turns the model cache off
  uint64_t modelStoreBytes = 512ull << 20;  // uploaded models kept for renders by id
  uint64_t bakeCacheBytes = 1ull << 30;
  std::string bakeRedis;    // HOST:PORT of a bake cache shared by replicas; empty: none
  bool validation = false;  // the Vulkan validation layer
  size_t renderers = 1;     // renderers made at most: one for each worker that renders at once
  DeviceChoice device = DeviceChoice::Cpu;
};

class RenderService {
 public:
  explicit RenderService(const ServiceOptions& options);

  // `cancel` carries the request's deadline to the loader, the bake and the renderer: a job
  // past it throws Cancelled within a fraction of a second. Each stage is told to `progress`.
  ServiceResponse render(const ServiceRequest& request, const Cancellation& cancel = Cancellation::none(),
                         JobProgress& progress = JobProgress::untracked());
  ServiceResponse bake(const ServiceRequest& request, const Cancellation& cancel = Cancellation::none(),
                       JobProgress& progress = JobProgress::untracked());
  // POST /v1/models: loads the model (refused as a render would refuse it), keeps it in the
  // model store, and answers its modelSummary (model_summary.h) as JSON.
  ServiceResponse storeModel(std::shared_ptr<const StoredModel> upload, const Cancellation& cancel = Cancellation::none(),
                             JobProgress& progress = JobProgress::untracked());

  Metrics& metrics() { return metrics_; }
  // What the Vulkan validation layer said to the service's renderers (ServiceOptions::validation).
  std::vector<std::string> validationMessages() const { return renderers_.validationMessages(); }
  const ServiceOptions& options() const { return options_; }

 private:
  struct Loaded {
    SceneDescription scene;
    std::shared_ptr<const StoredModel> stored;  // the model named by id
    std::vector<uint8_t> uploadedBytes;         // else the model file the request carries
    std::string modelName;
    std::shared_ptr<const Model> model;
    bool cacheHit = false;

    const std::vector<uint8_t>& modelBytes() const { return stored ? stored->bytes : uploadedBytes; }
    // The files beside the model file: the stored model's, or the request's.
    const UploadedFiles& modelFiles(const ServiceRequest& request) const { return stored ? stored->files : request.files; }
  };
  Loaded load(const ServiceRequest& request, bool outputQuery, const Cancellation& cancel);
  std::shared_ptr<const StoredModel> stored(const std::string& id);
  // Through the model cache, by `key` (a content hash and the pose's poseKey), loaded in `pose`.
  std::shared_ptr<const Model> model(const std::string& key, const std::vector<uint8_t>& bytes, const std::string& name,
                                     const UploadedFiles& files, const std::optional<AnimationTime>& pose, bool& hit,
                                     const Cancellation& cancel);

  ServiceOptions options_;
  Metrics metrics_;
  RendererPool renderers_;
  ThicknessBakes bakes_;
  ModelCache models_;
  ModelStore store_;
};

}  // namespace lucent
