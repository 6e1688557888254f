#include "service/render_service.h"

#include <chrono>

#include <nlohmann/json.hpp>

#include "core/bake_settings.h"
#include "core/content_hash.h"
#include "core/elapsed.h"
#include "core/number_text.h"
#include "gltf/gltf_loader.h"
#include "image/image_output.h"
#include "pipeline/bake_output.h"
#include "pipeline/scene_render.h"
#include "pipeline/turntable.h"
#include "scene/resolved_scene.h"
#include "service/model_summary.h"
#include "service/problem.h"

namespace lucent {
namespace {

using Clock = std::chrono::steady_clock;

// A bake setting given as a query parameter, by its flag's name (bake_settings.h).
void setBakeSetting(bake::Settings& settings, const std::string& name, const std::string& value) {
  const bake::SettingDescription* d = bake::settingFlagged(name);
  if (const bake::SettingDescription* named = d ? nullptr : bake::settingNamed(name))
    throw InputError("?" + name, "is the scene's name of the bake setting ?" + std::string(named->flag));
  if (!d) throw InputError("?" + name, "is not a bake setting, nor material or format");
  bake::setFromText(settings, *d, value, "?" + name);
}

RendererOptions rendererOptions(const ServiceOptions& o) {
  RendererOptions r;
  r.vulkan.validation = o.validation;
  r.vulkan.device = o.device;
  r.textureLimits.maxDecodedBytes = o.limits.maxTextureBytes;
  return r;
}

int queryInt(const std::multimap<std::string, std::string>& query, const std::string& name, int fallback) {
  const auto it = query.find(name);
  return it == query.end() ? fallback : static_cast<int>(parseInteger("?" + name, it->second, 1, 16384));
}

// The output overrides of a bare-model request: ?width, ?height, ?format.
void applyQuery(SceneDescription& scene, const std::multimap<std::string, std::string>& query) {
  scene.output.width = queryInt(query, "width", scene.output.width);
  scene.output.height = queryInt(query, "height", scene.output.height);
  if (const auto it = query.find("format"); it != query.end()) {
    scene.output.format = formatFromExtension("." + it->second);
    if (!scene.output.format) throw InputError("?format", "expects png, jpeg, webp or exr, got '" + it->second + "'");
  }
}

void checkPixels(const OutputDescription& o, int64_t maxPixels) {
  const int64_t pixels = int64_t(o.width) * o.height;
  if (pixels > maxPixels)
    throw InputError("/output",
                     std::to_string(o.width) + "x" + std::to_string(o.height) + " is more than the " + std::to_string(maxPixels) +
                         " pixels this service renders",
                     InputErrorKind::TooLarge);
}

// ?views=N (1 to 360) and ?views-as=sheet (the default) or animation: a turntable in one
// response; neither, a single image.
struct TurntableQuery {
  int views = 1;
  std::optional<ViewsAs> as;  // set: a turntable
};
TurntableQuery turntableQuery(const std::multimap<std::string, std::string>& query) {
  TurntableQuery t;
  if (const auto it = query.find("views"); it != query.end()) {
    t.views = static_cast<int>(parseInteger("?views", it->second, 1, 360));
    t.as = ViewsAs::Sheet;
  }
  if (const auto it = query.find("views-as"); it != query.end()) {
    const auto named = kViewsAsNames.find(it->second);
    if (named == kViewsAsNames.end() || named->second == ViewsAs::Images)
      throw InputError("?views-as", "expects sheet or animation (a response is one file), got '" + it->second + "'");
    t.as = named->second;
  }
  return t;
}

// A model uploaded to the store is cached under its id, which is a content hash already: a
// render by id hashes nothing.
std::string modelCacheKeyOf(const std::string& storedId) { return "stored:" + storedId; }

}  // namespace

RenderService::RenderService(const ServiceOptions& options)
    : options_(options),
      renderers_(rendererOptions(options), options.renderers),
      bakes_(std::make_shared<bake::BakeCache>(options.cacheDir + "/bake", options.bakeCacheBytes), options.limits.maxBakeRays),
      models_(options.modelCacheBytes),
      store_(options.modelStoreBytes) {
  if (!options.bakeRedis.empty()) bakes_.shareThrough(std::make_shared<RedisBakeStore>(options.bakeRedis, "--bake-redis"));
}

std::shared_ptr<const Model> RenderService::model(const std::string& key, const std::vector<uint8_t>& bytes, const std::string& name,
                                                  const UploadedFiles& files, const std::optional<AnimationTime>& pose, bool& hit,
                                                  const Cancellation& cancel) {
  std::shared_ptr<const Model> model = models_.find(key);
  hit = model != nullptr;
  metrics_.countCache("model", hit);
  if (!model) {
    Warnings warnings;
    ModelLimits limits;
    limits.maxTriangles = options_.limits.maxTriangles;
    limits.maxDecodedBytes = options_.limits.maxGeometryBytes;
    limits.textures.maxDecodedBytes = options_.limits.maxTextureBytes;
    model = loadModel(bytes, name, files, warnings, limits, cancel, pose);
    models_.insert(key, model);
    metrics_.setCacheBytes("model", models_.bytes());
  }
  return model;
}

// `outputQuery`: ?width, ?height and ?format describe the image (a render, not a bake).
RenderService::Loaded RenderService::load(const ServiceRequest& request, bool outputQuery, const Cancellation& cancel) {
  Loaded l;
  if (request.sceneJson) {
    l.scene = parseScene(*request.sceneJson, options_.limits.maxJsonDepth);
    if (l.scene.modelId) {
      l.stored = stored(*l.scene.modelId);
      l.modelName = l.stored->name;
    } else {
      l.modelName = isDataUri(l.scene.modelUri) ? "model (data: URI)" : l.scene.modelUri;
      l.uploadedBytes = request.files.readAt(l.scene.modelUri, "/model/uri");
    }
  } else {
    if (!request.bareModel) throw InputError("", "the request has no scene and no model");
    l.scene = thumbnailScene("model.glb");
    l.modelName = "model.glb";
    l.uploadedBytes = *request.bareModel;
  }
  if (outputQuery) {
    applyQuery(l.scene, request.query);
    if (!l.scene.output.format) l.scene.output.format = ImageFormat::Png;
    checkOutput(l.scene.output);
    checkPixels(l.scene.output, options_.limits.maxPixels);
  }
  const std::vector<uint8_t>& bytes = l.modelBytes();
  const UploadedFiles& files = l.modelFiles(request);
  const std::string key =
      (l.stored ? modelCacheKeyOf(*l.scene.modelId) : sha256Hex(bytes.data(), bytes.size()) + ":" + files.contentHash(l.modelName)) +
      poseKey(l.scene.animation);
  l.model = model(key, bytes, l.modelName, files, l.scene.animation, l.cacheHit, cancel);
  return l;
}

std::shared_ptr<const StoredModel> RenderService::stored(const std::string& id) {
  std::shared_ptr<const StoredModel> s = store_.find(id);
  metrics_.countCache("store", s != nullptr);
  if (!s)
    throw HttpProblem(problem(404, "model " + id +
                                       " is not in this service's model store (never uploaded here, or evicted since): upload it again "
                                       "with POST /v1/models"));
  return s;
}

ServiceResponse RenderService::storeModel(std::shared_ptr<const StoredModel> upload, const Cancellation& cancel, JobProgress& progress) {
  const auto start = Clock::now();
  progress.enter(JobStage::Loading);
  ServiceResponse out;
  store_.requireRoomFor(*upload);
  const std::string id = upload->id();
  bool hit = false;
  const auto m = model(modelCacheKeyOf(id), upload->bytes, upload->name, upload->files, std::nullopt, hit, cancel);
  store_.insert(id, upload);
  metrics_.setCacheBytes("store", store_.bytes());
  out.cache["model"] = hit ? "hit" : "miss";
  const nlohmann::json answer = modelSummary(id, upload->name, *m);
  const std::string body = answer.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  out.body.assign(body.begin(), body.end());
  out.contentType = "application/json";
  out.timings.push_back({"parse", msSince(start)});
  out.timings.push_back({"total", msSince(start)});
  return out;
}

ServiceResponse RenderService::render(const ServiceRequest& request, const Cancellation& cancel, JobProgress& progress) {
  const auto start = Clock::now();
  progress.enter(JobStage::Loading);
  ServiceResponse out;
  const TurntableQuery turntable = turntableQuery(request.query);
  Loaded l = load(request, true, cancel);
  if (turntable.as) checkAssembly(l.scene.output, turntable.views, *turntable.as, options_.limits.maxPixels, "?views-as");
  const double loadMs = msSince(start);
  out.cache["model"] = l.cacheHit ? "hit" : "miss";
  const RendererPool::Lease renderer = renderers_.acquire(l.model.get());
  // A turntable's views share the model, its bake and its GPU copy; each is a frame of its own.
  // The first's parse, bake, upload and caches are the request's; the render is every view's.
  const RenderProgress told{[&](const std::string& material, double fraction) { progress.baking(material, fraction); },
                            [&] { progress.enter(JobStage::Drawing); }};
  std::vector<RenderedScene> views;
  for (int i = 0; i < turntable.views; ++i) {
    SceneDescription scene = l.scene;
    if (turntable.as) turnView(scene, i, turntable.views, "?views");
    views.push_back(renderScene(scene, l.model, bakes_, renderer.renderer(), request.files, cancel, told));  // scene files: the request's
  }
  const RenderedScene& rendered = views.front();
  out.timings.push_back({"parse", loadMs + rendered.baked.resolveMs});

  const BakedScene& baked = rendered.baked;
  out.timings.push_back({"bake", baked.ms});
  std::string bakeCache = baked.needed == 0 ? "none" : baked.reused ? "reused" : "hit";
  for (const MaterialBake& b : baked.bakes) {
    metrics_.countCache("bake", b.cacheHit);
    if (!b.cacheHit) bakeCache = "miss";
  }
  out.cache["bake"] = bakeCache;

  const RenderStats& s = rendered.frame.stats;
  out.timings.push_back({"upload", s.uploadMs});
  double renderMs = 0;
  for (const RenderedScene& view : views) {
    const RenderStats& v = view.frame.stats;
    renderMs += v.shadowMs + v.gbufferMs + v.lightingMs + v.postMs + v.readbackMs;
  }
  out.timings.push_back({"render", renderMs});
  out.cache["gpu"] = s.gpuSceneReused ? "hit" : "miss";
  out.cache["gbuffer"] = s.gbufferReused ? "hit" : "miss";
  out.cache["shadows"] = s.shadowViews == 0 ? "none" : s.shadowsReused ? "hit" : "miss";
  out.cache["environment"] = s.environment;

  progress.enter(JobStage::Encoding);
  const auto encodeStart = Clock::now();
  if (!turntable.as) {
    out.body = encodeImage(rendered.frame, l.scene.output.encoding());
  } else {
    std::vector<RenderedImage> frames;
    for (RenderedScene& view : views) frames.push_back(std::move(view.frame));
    out.body = assembledViews(frames, l.scene.output, *turntable.as);
  }
  out.contentType = mimeType(l.scene.output.resolvedFormat());
  out.timings.push_back({"encode", msSince(encodeStart)});
  out.timings.push_back({"total", msSince(start)});
  for (const auto& [stage, ms] : out.timings) metrics_.observeStage(stage, ms / 1000);
  metrics_.setCacheBytes("bake", bakes_.diskCacheBytes());
  return out;
}

ServiceResponse RenderService::bake(const ServiceRequest& request, const Cancellation& cancel, JobProgress& progress) {
  const auto start = Clock::now();
  progress.enter(JobStage::Loading);
  ServiceResponse out;
  Loaded l = load(request, false, cancel);
  out.cache["model"] = l.cacheHit ? "hit" : "miss";
  bake::Settings settings;
  std::vector<std::string> names;
  std::string format = "png";
  for (const auto& [name, value] : request.query) {
    if (name == "material")
      names.push_back(value);
    else if (name == "format")
      format = value;
    else if (name != "width" && name != "height")
      setBakeSetting(settings, name, value);
  }
  const std::optional<BakeOutput> output = bakeOutputNamed(format);
  if (!output) throw InputError("?format", "expects png, exr or glb, got '" + format + "'");
  const std::vector<int> materials = materialsToBake(*l.model, names, l.modelName, "?material");
  out.timings.push_back({"parse", msSince(start)});

  const auto bakeStart = Clock::now();
  std::vector<MaterialBake> results;
  for (int m : materials) {
    try {
      const std::string label = "'" + l.model->materials[m].name + "'";
      results.push_back(bakes_.bakeMaterial(l.model, m, settings, [&](double fraction) {
        cancel.check();
        progress.baking(label, fraction);
      }));
    } catch (const bake::BakeError& e) {
      throw InputError("?" + bake::flagOf(e.field), "cannot bake material '" + l.model->materials[m].name + "': " + e.what(),
                       e.overBudget ? InputErrorKind::TooLarge : InputErrorKind::Unrenderable);
    }
    metrics_.countCache("bake", results.back().cacheHit);
  }
  out.timings.push_back({"bake", msSince(bakeStart)});
  out.cache["bake"] = std::all_of(results.begin(), results.end(), [](const MaterialBake& b) { return b.cacheHit; }) ? "hit" : "miss";

  progress.enter(JobStage::Encoding);
  const auto encodeStart = Clock::now();
  if (*output == BakeOutput::Glb) {
    Warnings warnings;
    out.body = modelWithBakes(l.modelBytes(), l.modelName, l.modelFiles(request), *l.model, results, warnings);
  } else {
    if (results.size() != 1)
      throw InputError(
          "?material",
          "the model has " + std::to_string(results.size()) + " materials to bake: name one with ?material=NAME, or ask for ?format=glb",
          InputErrorKind::Unrenderable);
    out.body = thicknessMapFile(results[0], *output, 16, "?format", "ask for ?format=glb");
  }
  out.contentType = mediaType(*output);
  out.timings.push_back({"encode", msSince(encodeStart)});
  out.timings.push_back({"total", msSince(start)});
  for (const auto& [stage, ms] : out.timings) metrics_.observeStage(stage, ms / 1000);
  metrics_.setCacheBytes("bake", bakes_.diskCacheBytes());
  return out;
}

}  // namespace lucent
