#include "gpu/renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <list>
#include <mutex>

#include "core/elapsed.h"
#include "core/invariant.h"
#include "core/recently_used.h"
#include "gpu/environment_maps.h"
#include "gpu/forward_pass.h"
#include "gpu/frame_descriptors.h"
#include "gpu/frame_reuse.h"
#include "gpu/frame_targets.h"
#include "gpu/gbuffer_pass.h"
#include "gpu/gpu_types.h"
#include "gpu/lighting_pass.h"
#include "gpu/material_table.h"
#include "gpu/point_and_line_sizes.h"
#include "gpu/post_pass.h"
#include "gpu/readback.h"
#include "gpu/sampler_cache.h"
#include "gpu/shadow_pass.h"
#include "gpu/shadow_views.h"
#include "gpu/stage_timestamps.h"

namespace lucent {
namespace {

static_assert(gpu::MAX_LIGHTS == kMaxLights && gpu::AOV_COUNT == kAovCount && gpu::AOV_EMISSION == static_cast<int>(Aov::Emission));
static_assert(gpu::TONEMAP_ACES == static_cast<int>(Tonemap::Aces) && gpu::TONEMAP_CLAMP == static_cast<int>(Tonemap::None));

using Clock = std::chrono::steady_clock;

// The images scenes named that a GpuScene keeps for later frames, at most (gpuScene).
constexpr size_t kKeptSceneImages = 32;

// The prefiltered levels: trilinear, wrapping in u (azimuth), clamped in v (the poles).
constexpr SamplerState kEnvironmentSampler{kGltfLinear, kGltfLinearMipmapLinear, kGltfRepeat, kGltfClampToEdge};

// A 1x1 white texture, bound where a material has no texture in a slot.
Image whiteTexture(const VulkanContext& vulkan) { return uploadTexture(vulkan, DecodedImage{1, 1, {0xff, 0xff, 0xff, 0xff}}, false); }

// Which of the model's primitives the forward pass draws (drawnBlended), with the scene's materials.
std::vector<bool> blendedPrimitives(const Model& model, const ResolvedScene& scene) {
  std::vector<bool> blended;
  for (const Primitive& p : model.primitives) blended.push_back(scene.materials[p.material].drawnBlended(p));
  return blended;
}

// The G-buffer layers the surfaces it draws need, bit GBUFFER_LAYER_* set (fittedLayers fits
// them to the frame's targets).
uint32_t gbufferLayers(const Model& model, const std::vector<gpu::MaterialData>& materials, const std::vector<bool>& blended) {
  uint32_t layers = 0;
  for (size_t i = 0; i < model.primitives.size(); ++i)
    if (!blended[i]) layers |= materials[model.primitives[i].material].layers();
  model.pointsAndLines.forEachPrimitive([&](const Primitive& p) { layers |= materials[p.material].layers(); });
  return layers;
}

// A frame that needs more layers than its targets hold leaves the last out (fittedLayers): only
// anisotropy, the last of five, can be.
Warnings leftOutLayerWarnings(uint32_t leftOut) {
  Warnings w;
  LUCENT_CHECK((leftOut & ~(1u << gpu::GBUFFER_LAYER_ANISOTROPY)) == 0, "only the anisotropy layer is left out of a frame");
  static const std::string kAnisotropyLeftOut =
      "KHR_materials_anisotropy is drawn isotropic on this frame's opaque surfaces: they need five G-buffer layers (specular, "
      "clear coat, sheen, iridescence, anisotropy) and the device holds four (shading.md, Anisotropy)";
  if (leftOut) w.add(kAnisotropyLeftOut);
  return w;
}

// The size a frame renders at: the output's, twice on a side for SSAA 4x.
vk::Extent2D internalExtent(const OutputDescription& o) {
  const uint32_t scale = o.antialias == Antialias::Ssaa4 ? 2 : 1;
  return {o.width * scale, o.height * scale};
}

// `blended`, by primitive: the forward pass draws it, only in beauty: every other layer holds
// the opaque surfaces, as AOVs do (the G-buffer never draws them). `layers`: gbufferLayers'.
FrameShape frameShape(const OutputDescription& o, uint32_t layers, const std::vector<bool>& blended) {
  const bool anyBlended = std::find(blended.begin(), blended.end(), true) != blended.end() && !o.layer;
  const vk::Extent2D output(o.width, o.height);
  const vk::Extent2D internal = internalExtent(o);
  // Float targets where the output keeps more than 8 bits, or AOVs, which are float.
  const bool floatOutput = o.resolvedBitDepth() > 8 || !o.aovs.empty();
  uint32_t aovs = 0;
  for (Aov aov : o.aovs) aovs |= 1u << static_cast<int>(aov);
  return {internal,
          output,
          aovs,
          o.antialias == Antialias::Fxaa,
          anyBlended,
          floatOutput ? GbufferPrecision::Float : GbufferPrecision::Display,
          fittedLayers(layers)};
}

uint64_t internalPixels(const FrameShape& shape) { return uint64_t(shape.internal.width) * shape.internal.height; }

// The frame's shadow views: none where no light casts, or where nothing would show a shadow:
// no surface casts (the G-buffer's triangles do, lit or not; blended ones, points and lines do
// not), or nothing the G-buffer draws is lit, without a direct term to shadow.
ShadowViews frameShadows(const Model& model, const ResolvedScene& scene, const std::vector<bool>& blended) {
  auto litMaterial = [&](const Primitive& p) { return !scene.materials[p.material].base.unlit; };
  bool casts = false, lit = false;
  for (size_t i = 0; i < model.primitives.size(); ++i) {
    casts = casts || !blended[i];
    lit = lit || (!blended[i] && litMaterial(model.primitives[i]));
  }
  model.pointsAndLines.forEachPrimitive([&](const Primitive& p) { lit = lit || litMaterial(p); });
  if (!casts || !lit) return {{}, std::vector<ShadowViews::Range>(scene.lights.size()), 0};
  const int resolution = scene.shadows.resolution;
  return shadowViews(scene.lights, model.bounds, resolution, maxShadowViews(resolution));
}

// The views as shadows.glsl reads them; one placeholder when there are none.
std::vector<gpu::ShadowView> shadowViewTable(const ShadowViews& shadows, uint32_t resolution) {
  std::vector<gpu::ShadowView> table;
  for (const ShadowView& v : shadows.views)
    table.push_back({glm::mat4(v.viewProjection), glm::vec4(float(v.texel), v.perspective ? 1.0f : 0.0f, float(resolution), 0)});
  if (table.empty()) table.emplace_back();
  return table;
}

std::vector<gpu::LightData> lightTable(const ResolvedScene& scene, const ShadowViews& shadows) {
  std::vector<gpu::LightData> lights;
  for (size_t k = 0; k < scene.lights.size(); ++k) {
    const Light& l = scene.lights[k];
    const int type = l.type == LightType::Directional ? gpu::LIGHT_DIRECTIONAL
                     : l.type == LightType::Point     ? gpu::LIGHT_POINT
                                                      : gpu::LIGHT_SPOT;
    const ShadowViews::Range views = shadows.lights[k];
    lights.push_back({glm::vec4(glm::vec3(l.position), float(type)), glm::vec4(glm::vec3(l.direction), l.range),
                      glm::vec4(glm::vec3(l.radiantColor), l.translucencyScale),
                      glm::vec4(l.cosOuter, l.cosInner, float(views.first), float(views.count))});
  }
  if (lights.empty()) lights.push_back({});  // keeps the buffer non-empty; LIGHT_COUNT stays 0
  return lights;
}

// The scene's camera at the frame's internal size.
Camera internalCamera(const ResolvedScene& scene) {
  Camera camera = scene.camera;
  const vk::Extent2D internal = internalExtent(scene.output);
  camera.width = internal.width;
  camera.height = internal.height;
  return camera;
}

// Where the frame samples textures: the camera, and the shadow maps (material_table.h).
SamplingViews samplingViews(const ResolvedScene& scene, const ShadowViews& shadows) {
  const Camera camera = internalCamera(scene);
  SamplingViews views{{camera.viewProjection(), double(camera.width), double(camera.height)}, {}};
  const double resolution = scene.shadows.resolution;
  for (const ShadowView& v : shadows.views) views.shadowMaps.push_back({v.viewProjection, resolution, resolution});
  return views;
}

gpu::FrameData frameData(const ResolvedScene& scene, const FrameShape& shape, const VulkanContext::Widest& widest,
                         const GpuEnvironment* environment) {
  const vk::Extent2D internal = shape.internal;
  const Camera camera = internalCamera(scene);
  const glm::dmat4 viewProjection = camera.viewProjection();
  gpu::FrameData frame{glm::mat4(viewProjection),
                       glm::mat4(glm::inverse(viewProjection)),
                       glm::vec3(camera.eye),
                       camera.projection == Projection::Orthographic ? 1.0f : 0.0f,
                       glm::vec3(camera.forward),
                       pointAndLineSizes(shape, widest).pointSize,
                       glm::vec3(scene.ambient),
                       static_cast<float>(scene.minLightDistance * scene.minLightDistance),
                       glm::uvec2(internal.width, internal.height),
                       static_cast<uint32_t>(scene.lights.size()),
                       0,
                       glm::vec4(0),
                       {}};
  if (environment) {
    const ResolvedEnvironment& e = *scene.environment;
    const float lastLevel = static_cast<float>(environment->specular.mipLevels - 1);
    frame.environment = glm::vec4(std::cos(e.rotation), std::sin(e.rotation), e.intensity, lastLevel);
    for (int k = 0; k < 9; ++k) frame.irradianceSh[k] = glm::vec4(glm::vec3(environment->irradiance[k]), 0);
  }
  return frame;
}

}  // namespace

struct Renderer::Impl {
  explicit Impl(const RendererOptions& options);

  RenderedFrame render(const std::shared_ptr<const Model>& model, const ResolvedScene& scene, const FileResolver& files,
                       const Cancellation& cancel);
  GpuScene& gpuScene(const std::shared_ptr<const Model>& model, bool& reused);
  FrameTargets& targets(const FrameShape& shape);
  void trimKeptTargets(uint64_t morePixels);
  template <typename T>
  void upload(Buffer& buffer, const std::vector<T>& values, vk::BufferUsageFlags usage);
  // What a frame binds and which variants it runs, settled before it is recorded.
  struct FrameBindings {
    GbufferPass::Sets gbufferSets;
    vk::DescriptorSet lightingSet;
    LightingPass::Variant lighting;
    vk::DescriptorSet forwardSet;  // when the frame draws blended surfaces
    struct Post {
      PostPass* pass;
      vk::DescriptorSet set;
      PostPass::Variant variant;
      vk::Extent2D extent;
    };
    std::vector<Post> posts;  // the resolve, FXAA, or the resolve then FXAA
    int tonemap = 0;
    gpu::OutputConstants output;
    glm::vec3 eye, forward;                  // the camera, for the forward pass's order
    std::vector<bool> blended;               // by primitive: the forward pass draws it (drawnBlended), the G-buffer pass does not
    const ShadowMaps* shadowMaps = nullptr;  // null: no shadow pass
  };
  FrameBindings bindFrame(const GpuScene& gpu, const ResolvedScene& scene, const std::vector<gpu::MaterialData>& materials,
                          std::vector<bool> blended, const GpuEnvironment* environment, const ShadowMaps* shadowMaps,
                          FrameDescriptors& descriptors, const FrameTargets& t);
  const GpuEnvironment* environment(const ResolvedScene& scene, const FileResolver& files, const Cancellation& cancel, RenderStats& stats);
  // What the frame draws of the passes that a kept result can stand for (frame_reuse.h).
  struct Redrawn {
    bool shadows, gbuffer;
  };
  Redrawn takeOrRedraw(FrameTargets& t, ShadowMaps* maps, const DrawnInputs& gbuffer, const DrawnInputs& shadows) const;
  void recordFrame(const vk::raii::CommandBuffer& cmd, const GpuScene& gpu, const std::vector<gpu::MaterialData>& materials,
                   const ShadowViews& shadows, const FrameBindings& b, const FrameTargets& t, Redrawn redrawn);

  RendererOptions options;
  VulkanContext vulkan;
  SamplerCache samplers;
  GbufferPass gbufferPass;
  ForwardPass forwardPass;
  LightingPass lightingPass;
  ShadowPass shadowPass;
  PostPass resolvePass, fxaaPass;
  StageTimestamps timestamps;
  EnvironmentMaps environments;
  Image placeholderTexture;
  Buffer frameBuffer, materialBuffer, lightBuffer, counterBuffer, shadowViewBuffer;
  std::list<std::pair<const Model*, std::unique_ptr<GpuScene>>> scenes;  // most recent first
  // The targets of the last frames, most recent first, their internal pixels together at most
  // kKeptTargetPixels: a frame of a kept shape takes its targets, and its G-buffer where it
  // would draw the same (the preview page's 256^2 and 512^2 frames are kept side by side).
  std::list<std::unique_ptr<FrameTargets>> keptTargets;
  std::mutex mutex;  // one frame at a time: the per-frame buffers are shared
};

Renderer::Impl::Impl(const RendererOptions& opts)
    : options(opts),
      vulkan(options.vulkan),
      samplers(vulkan.device()),
      gbufferPass(vulkan.device()),
      forwardPass(vulkan.device(), gbufferPass.materialSetLayout()),
      lightingPass(vulkan.device()),
      shadowPass(vulkan, gbufferPass),
      resolvePass(vulkan.device(), PostPass::Filter::SsaaResolve),
      fxaaPass(vulkan.device(), PostPass::Filter::Fxaa),
      timestamps(vulkan),
      environments(vulkan),
      placeholderTexture(whiteTexture(vulkan)),
      frameBuffer(vulkan.createBuffer(sizeof(gpu::FrameData), vk::BufferUsageFlagBits::eUniformBuffer)),
      counterBuffer(vulkan.createBuffer(sizeof(gpu::Counters), vk::BufferUsageFlagBits::eStorageBuffer)) {}

GpuScene& Renderer::Impl::gpuScene(const std::shared_ptr<const Model>& model, bool& reused) {
  // The address is a safe key: each GpuScene holds its model, so no other model can take its address.
  auto* hit = findAndRaise(scenes, [&](const auto& e) { return e.first == model.get(); });
  // The images scenes named stay with the GpuScene for the frames that follow; a preview that
  // swaps replaced textures would pile them up until they filled its table or its texture
  // budget, so past kKeptSceneImages of them, or half the budget, it starts afresh.
  if (hit) {
    const auto [images, bytes] = hit->second->sceneImages();
    if (images > kKeptSceneImages || bytes > options.textureLimits.maxDecodedBytes / 2) {
      scenes.pop_front();
      hit = nullptr;
    }
  }
  reused = hit != nullptr;
  if (reused) return *hit->second;
  scenes.emplace_front(model.get(), std::make_unique<GpuScene>(vulkan, model));
  while (scenes.size() > std::max<size_t>(1, options.gpuSceneCacheEntries)) scenes.pop_back();
  return *scenes.front().second;
}

FrameTargets& Renderer::Impl::targets(const FrameShape& shape) {
  if (auto* kept = findAndRaise(keptTargets, [&](const auto& t) { return t->shape == shape; })) return **kept;
  trimKeptTargets(internalPixels(shape));  // their memory first, then the new targets'
  keptTargets.push_front(std::make_unique<FrameTargets>(vulkan, gbufferPass.renderPass(shape), forwardPass.renderPass(), shape));
  return *keptTargets.front();
}

// Frees the least recently used targets until those kept, and `morePixels` besides, fit
// kKeptTargetPixels: a frame larger than that keeps none.
void Renderer::Impl::trimKeptTargets(uint64_t morePixels) {
  uint64_t pixels = morePixels;
  for (const auto& t : keptTargets) pixels += internalPixels(t->shape);
  for (; !keptTargets.empty() && pixels > kKeptTargetPixels; keptTargets.pop_back()) pixels -= internalPixels(keptTargets.back()->shape);
}

// Grows `buffer` (to twice its size, at least) when `values` do not fit, then copies them in.
template <typename T>
void Renderer::Impl::upload(Buffer& buffer, const std::vector<T>& values, vk::BufferUsageFlags usage) {
  const size_t bytes = values.size() * sizeof(T);
  if (!*buffer.buffer || buffer.size < bytes) buffer = vulkan.createBuffer(std::max<size_t>(bytes, 2 * buffer.size), usage);
  std::memcpy(buffer.mapped, values.data(), bytes);
}

// The scene's environment on the device, computed on its first use; null when it has none.
const GpuEnvironment* Renderer::Impl::environment(const ResolvedScene& scene, const FileResolver& files, const Cancellation& cancel,
                                                  RenderStats& stats) {
  if (!scene.environment) return nullptr;
  const auto start = Clock::now();
  bool reused = false;
  const GpuEnvironment& e = environments.environment(*scene.environment, files, cancel, reused);
  stats.environment = reused ? "hit" : "miss";
  stats.environmentMs = msSince(start);
  return &e;
}

Renderer::Impl::FrameBindings Renderer::Impl::bindFrame(const GpuScene& gpu, const ResolvedScene& scene,
                                                        const std::vector<gpu::MaterialData>& materials, std::vector<bool> blended,
                                                        const GpuEnvironment* environment, const ShadowMaps* shadowMaps,
                                                        FrameDescriptors& descriptors, const FrameTargets& t) {
  const OutputDescription& o = scene.output;
  const FrameBuffers buffers{frameBuffer, materialBuffer, lightBuffer, counterBuffer};
  FrameBindings b;
  b.gbufferSets = gbufferPass.bind(descriptors, buffers, slotTextures(materials, gpu, samplers, placeholderTexture));
  // Without an environment the placeholder stands in for its levels, which that variant never
  // reads; the BRDF table is bound to every frame, as the sheen reads its albedo there (H4, H5).
  const auto shaderRead = vk::ImageLayout::eShaderReadOnlyOptimal;
  const vk::DescriptorImageInfo brdfTable{*samplers.linearClamp(), *environments.brdfLut().view, shaderRead};
  const EnvironmentTextures environmentTextures =
      environment ? EnvironmentTextures{{*samplers.sampler(kEnvironmentSampler), *environment->specular.view, shaderRead}, brdfTable}
                  : EnvironmentTextures{{*samplers.linearClamp(), *placeholderTexture.view, shaderRead}, brdfTable};
  const ShadowBindings shadows{shadowPass.mapsInfo(shadowMaps), shadowViewBuffer};
  b.shadowMaps = shadowMaps;
  const int shadowFilter = !shadowMaps                                      ? gpu::SHADOW_FILTER_NONE
                           : scene.shadows.filter == ShadowFilter::Bilinear ? gpu::SHADOW_FILTER_BILINEAR
                                                                            : gpu::SHADOW_FILTER_PCF;
  b.lightingSet = lightingPass.bind(descriptors, buffers, t, samplers.pointClamp(), environmentTextures, shadows);
  // A data layer (an input shown as its value) is only clamped and encoded; see lighting.comp's shownLayer.
  const bool dataLayer = o.layer && isDataLayer(*o.layer);
  b.tonemap = o.resolvedFormat() == ImageFormat::Exr ? gpu::TONEMAP_LINEAR : dataLayer ? gpu::TONEMAP_CLAMP : static_cast<int>(o.tonemap);
  b.lighting = {static_cast<int>(scene.lights.size()),
                scene.anyTranslucent(),
                static_cast<int>(t.shape.aovs),
                b.tonemap,
                t.shape.litOutput(),
                environment != nullptr,
                t.shape.precision,
                o.layer ? static_cast<int>(*o.layer) : gpu::LAYER_BEAUTY,
                shadowFilter,
                t.shape.layers};
  if (t.shape.blended) b.forwardSet = forwardPass.bind(descriptors, buffers, environmentTextures, shadows);
  if (t.shape.resolve()) {
    const Image& to = t.shape.fxaa ? t.resolved : t.final;
    const PostPass::Variant resolve{b.tonemap, t.shape.ssaa() ? 2 : 1, t.shape.fxaa ? gpu::OUTPUT_DISPLAY : gpu::OUTPUT_FINAL};
    b.posts.push_back({&resolvePass, resolvePass.bind(descriptors, t.radiance, to, samplers.linearClamp()), resolve, t.shape.output});
  }
  if (t.shape.fxaa)
    b.posts.push_back({&fxaaPass, fxaaPass.bind(descriptors, t.resolved, t.final, samplers.linearClamp()), {b.tonemap}, t.shape.output});
  b.output = {glm::vec4(o.background), static_cast<float>(dataLayer ? 1.0 : std::exp2(o.exposure))};
  b.blended = std::move(blended);
  b.eye = glm::vec3(scene.camera.eye);
  b.forward = glm::vec3(scene.camera.forward);
  return b;
}

// Which passes the frame draws: those whose kept result was drawn from other inputs than
// `gbuffer` and `shadows` (frame_reuse.h), or every one where options.reuseFrames is off. A
// result about to be redrawn holds nothing until its frame has run (a frame that throws leaves
// none to take).
Renderer::Impl::Redrawn Renderer::Impl::takeOrRedraw(FrameTargets& t, ShadowMaps* maps, const DrawnInputs& gbuffer,
                                                     const DrawnInputs& shadows) const {
  const Redrawn redrawn{!maps || !options.reuseFrames || maps->drawnFrom != shadows, !options.reuseFrames || t.gbufferDrawnFrom != gbuffer};
  if (redrawn.gbuffer) t.gbufferDrawnFrom.clear();
  if (maps && redrawn.shadows) maps->drawnFrom.clear();
  return redrawn;
}

// One command buffer for the whole frame: shadow maps -> G-buffer -> lighting -> forward -> SSAA
// resolve or FXAA -> read-back; the shadow maps and the G-buffer only where `redrawn` says.
void Renderer::Impl::recordFrame(const vk::raii::CommandBuffer& cmd, const GpuScene& gpu, const std::vector<gpu::MaterialData>& materials,
                                 const ShadowViews& shadows, const FrameBindings& b, const FrameTargets& t, Redrawn redrawn) {
  using S = vk::PipelineStageFlagBits;
  timestamps.reset(cmd);
  timestamps.write(cmd, S::eTopOfPipe, StageTimestamps::kStart);
  if (b.shadowMaps && redrawn.shadows) shadowPass.record(cmd, *b.shadowMaps, shadows.views, gpu, materials, b.gbufferSets, b.blended);
  timestamps.write(cmd, S::eBottomOfPipe, StageTimestamps::kShadows);
  t.recordToGeneral(cmd);
  if (redrawn.gbuffer)
    gbufferPass.record(cmd, t, gpu, materials, b.gbufferSets, b.blended, pointAndLineSizes(t.shape, vulkan.widest()).lineWidth);
  timestamps.write(cmd, S::eBottomOfPipe, StageTimestamps::kGbuffer);
  lightingPass.record(cmd, b.lightingSet, b.lighting, b.output, t.shape.internal);
  timestamps.write(cmd, S::eComputeShader, StageTimestamps::kLighting);
  if (t.shape.blended)
    forwardPass.record(cmd, t, gpu, materials,
                       {b.forwardSet, &b.gbufferSets.materials, &b.blended, b.lighting.lights, b.lighting.environment,
                        b.lighting.shadowFilter, b.eye, b.forward});
  for (const FrameBindings::Post& post : b.posts) post.pass->record(cmd, post.set, post.variant, b.output, post.extent);
  timestamps.write(cmd, S::eComputeShader, StageTimestamps::kPost);
  recordReadback(cmd, t);
  timestamps.write(cmd, S::eTransfer, StageTimestamps::kReadback);
}

RenderedFrame Renderer::Impl::render(const std::shared_ptr<const Model>& model, const ResolvedScene& scene, const FileResolver& files,
                                     const Cancellation& cancel) {
  std::lock_guard lock(mutex);
  cancel.check();  // it may have waited for the device
  const auto start = Clock::now();
  RenderStats stats;

  // Upload: geometry once per model, textures once per use, the small tables every frame.
  GpuScene& gpu = gpuScene(model, stats.gpuSceneReused);
  const std::vector<bool> blended = blendedPrimitives(gpu.model(), scene);
  const ShadowViews shadows = frameShadows(gpu.model(), scene, blended);
  const std::vector<gpu::MaterialData> materials =
      materialTable(gpu, scene, samplingViews(scene, shadows), files, options.textureLimits, cancel);
  stats.decodedTextureBytes = gpu.decodedTextureBytes();
  stats.deviceTextureBytes = gpu.deviceTextureBytes();
  upload(materialBuffer, materials, vk::BufferUsageFlagBits::eStorageBuffer);
  const GpuEnvironment* environment = this->environment(scene, files, cancel, stats);
  upload(lightBuffer, lightTable(scene, shadows), vk::BufferUsageFlagBits::eStorageBuffer);
  const auto resolution = static_cast<uint32_t>(scene.shadows.resolution);
  const std::vector<gpu::ShadowView> shadowTable = shadowViewTable(shadows, resolution);
  upload(shadowViewBuffer, shadowTable, vk::BufferUsageFlagBits::eStorageBuffer);
  ShadowMaps* shadowMaps = shadows.empty() ? nullptr : &shadowPass.maps(resolution, static_cast<uint32_t>(shadows.views.size()));
  const uint32_t layers = gbufferLayers(gpu.model(), materials, blended);
  FrameTargets& t = targets(frameShape(scene.output, layers, blended));
  stats.gbufferLayersLeftOut = layers & ~t.shape.layers;
  const gpu::FrameData frame = frameData(scene, t.shape, vulkan.widest(), environment);
  std::memcpy(frameBuffer.mapped, &frame, sizeof(frame));
  std::memset(counterBuffer.mapped, 0, sizeof(gpu::Counters));
  stats.uploadMs = msSince(start);
  cancel.check();  // the last point before the frame is submitted

  // The passes: bound first, so that the queue is held only while the frame is recorded and run.
  FrameDescriptors descriptors(vulkan.device(), static_cast<uint32_t>(materials.size()));
  const FrameBindings bindings = bindFrame(gpu, scene, materials, blended, environment, shadowMaps, descriptors, t);
  const auto frameStart = Clock::now();
  // What the G-buffer and shadow passes would draw from: the kept results are taken where it is
  // what they were drawn from (frame_reuse.h).
  DrawnInputs gbufferDrawn = gbufferInputs(gpu.serial(), frame, materials, blended);
  DrawnInputs shadowsDrawn = shadowInputs(gpu.serial(), shadowTable, materials, blended);
  const Redrawn redrawn = takeOrRedraw(t, shadowMaps, gbufferDrawn, shadowsDrawn);
  vulkan.submitAndWait([&](const vk::raii::CommandBuffer& cmd) { recordFrame(cmd, gpu, materials, shadows, bindings, t, redrawn); });
  t.gbufferDrawnFrom = std::move(gbufferDrawn);
  if (shadowMaps) shadowMaps->drawnFrom = std::move(shadowsDrawn);
  stats.gbufferReused = !redrawn.gbuffer;
  stats.shadowsReused = shadowMaps && !redrawn.shadows;

  // Statistics, and the image.
  timestamps.read(stats, msSince(frameStart));
  const auto* counters = static_cast<const gpu::Counters*>(counterBuffer.mapped);
  stats.tilesShaded = counters->tilesShaded;
  stats.tilesTranslucent = counters->tilesTranslucent;
  stats.lightTilePairs = counters->lightTilePairs;
  stats.lights = static_cast<uint32_t>(scene.lights.size());
  stats.translucencyPath = bindings.lighting.translucency;
  stats.shadowViews = static_cast<uint32_t>(shadows.views.size());
  stats.lightsLeftUnshadowed = shadows.lightsLeftUnshadowed;
  RenderedFrame out{readBack(t, scene.output), stats, leftOutLayerWarnings(stats.gbufferLayersLeftOut)};
  // A large frame's targets are not kept for the next: a 4096^2 EXR's are gigabytes, and a
  // service keeps a renderer for each worker.
  trimKeptTargets(0);
  if (uint64_t(resolution) * resolution * shadows.views.size() > kKeptTargetPixels) shadowPass.release();
  out.stats.totalMs = msSince(start);
  return out;
}

Renderer::Renderer(const RendererOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Renderer::~Renderer() = default;

RenderedFrame Renderer::render(const std::shared_ptr<const Model>& model, const ResolvedScene& scene, const FileResolver& files,
                               const Cancellation& cancel) {
  LUCENT_CHECK(scene.lights.size() <= gpu::MAX_LIGHTS, "a resolved scene keeps at most MAX_LIGHTS lights (the schema, resolveLights)");
  return impl_->render(model, scene, files, cancel);
}

const std::string& Renderer::deviceName() const { return impl_->vulkan.deviceName(); }
std::vector<std::string> Renderer::validationMessages() const { return impl_->vulkan.validationMessages(); }
uint32_t Renderer::validationMessageCount() const { return impl_->vulkan.validationMessageCount(); }

}  // namespace lucent
