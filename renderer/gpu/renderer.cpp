#include "gpu/renderer.h"
#include "core/file_resolver.h"

#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "gpu/gpu_types.h"
#include "shaders/fxaa_comp.h"
#include "shaders/gbuffer_frag.h"
#include "shaders/gbuffer_vert.h"
#include "shaders/lighting_comp.h"
#include "shaders/resolve_comp.h"

namespace lucent {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

constexpr vk::Format kDepthFormat = vk::Format::eD32Sfloat;
constexpr std::array<vk::Format, 4> kGbufferFormats = {vk::Format::eR8G8B8A8Unorm, vk::Format::eR16G16B16A16Unorm,
                                                       vk::Format::eR16G16B16A16Sfloat, vk::Format::eR16G16B16A16Sfloat};
constexpr vk::Format kHdrFormat = vk::Format::eR32G32B32A32Sfloat;

// Timestamps written around the stages of a frame.
enum Stamp { kStampStart, kStampGbuffer, kStampLighting, kStampPost, kStampReadback, kStampCount };

vk::raii::ShaderModule shaderModule(const vk::raii::Device& device, const uint32_t* code, size_t bytes) {
  return vk::raii::ShaderModule(device, vk::ShaderModuleCreateInfo({}, bytes, code));
}

vk::Filter filterOf(int gltf, vk::Filter fallback) {
  if (gltf == 9728 || gltf == 9984 || gltf == 9986) return vk::Filter::eNearest;
  if (gltf == 9729 || gltf == 9985 || gltf == 9987) return vk::Filter::eLinear;
  return fallback;
}
vk::SamplerMipmapMode mipmapOf(int minFilter) {
  return minFilter == 9984 || minFilter == 9985 ? vk::SamplerMipmapMode::eNearest : vk::SamplerMipmapMode::eLinear;
}
bool mipmapped(int minFilter) { return minFilter == 0 || minFilter >= 9984; }
vk::SamplerAddressMode wrapOf(int gltf) {
  if (gltf == 33071) return vk::SamplerAddressMode::eClampToEdge;
  if (gltf == 33648) return vk::SamplerAddressMode::eMirroredRepeat;
  return vk::SamplerAddressMode::eRepeat;
}

vk::DescriptorSetLayoutBinding binding(uint32_t index, vk::DescriptorType type, vk::ShaderStageFlags stages, uint32_t count = 1) {
  return vk::DescriptorSetLayoutBinding(index, type, count, stages);
}

glm::vec4 row(const glm::mat3& m, int r) { return {m[0][r], m[1][r], m[2][r], 0}; }

// Images a frame renders into, kept between frames that need the same ones.
struct FrameTargets {
  vk::Extent2D internal, output;  // internal: the output's, or twice it for SSAA
  bool aovs = false, fxaa = false;
  Image depth;
  std::array<Image, 4> gbuffer;
  Image radiance;  // SSAA's samples
  Image resolved;  // FXAA's input
  Image final;
  std::vector<Image> aovImages;  // 9 when AOVs are on, else 1 placeholder
  vk::raii::Framebuffer framebuffer{nullptr};
  Buffer finalReadback;
  std::vector<Buffer> aovReadback;
};

// What a draw's G-buffer fragment stage reads (gbuffer.frag's specialisation constants).
struct GbufferKey {
  bool textured, vertexColor, vertexThickness, meshTangents, derivativeFrame;
  auto operator<=>(const GbufferKey&) const = default;
};

GbufferKey gbufferKey(const Primitive& p, const gpu::MaterialData& m) {
  bool textured = false;
  for (const gpu::TextureSlot& slot : m.slots) textured = textured || slot.indexTexCoord.x >= 0;
  const bool normalMap = m.slots[gpu::kSlotNormal].indexTexCoord.x >= 0;
  return {textured, p.hasColor, int(m.tint.w) == gpu::kThicknessVertex, normalMap && p.hasTangents, normalMap && !p.hasTangents};
}

struct LightingKey {
  int lights;
  bool translucency, aovs;
  int tonemap, output;  // lighting.comp's TONEMAP and OUTPUT
  auto operator<=>(const LightingKey&) const = default;
};
struct PostKey {
  int tonemap;
  bool fxaa;
  auto operator<=>(const PostKey&) const = default;
};
struct SamplerKey {
  SamplerState state;
  bool operator<(const SamplerKey& o) const {
    return std::tie(state.magFilter, state.minFilter, state.wrapS, state.wrapT) <
           std::tie(o.state.magFilter, o.state.minFilter, o.state.wrapS, o.state.wrapT);
  }
};

}  // namespace

struct Renderer::Impl {
  explicit Impl(const RendererOptions& options);

  RenderedFrame render(const std::shared_ptr<const Model>& model, const ResolvedScene& scene, const FileResolver& files,
                       const Cancellation& cancel);

  GpuScene& gpuScene(const std::shared_ptr<const Model>& model, bool& reused);
  FrameTargets& targets(vk::Extent2D internal, vk::Extent2D output, bool aovs, bool fxaa);
  const vk::raii::Pipeline& gbufferPipeline(const GbufferKey& key);
  const vk::raii::Pipeline& lightingPipeline(const LightingKey& key);
  const vk::raii::Pipeline& postPipeline(const PostKey& key);
  const vk::raii::Sampler& sampler(const SamplerState& state);
  std::vector<gpu::MaterialData> materialTable(GpuScene& gpu, const ResolvedScene& scene, const FileResolver& files);
  gpu::TextureSlot textureSlot(GpuScene& gpu, const TextureRef& ref, bool srgb);
  void ensureBuffer(Buffer& b, size_t bytes, vk::BufferUsageFlags usage);
  void createGbufferPass();

  RendererOptions options;
  VulkanContext vulkan;
  vk::raii::Sampler pointSampler{nullptr}, linearClampSampler{nullptr};
  std::map<SamplerKey, vk::raii::Sampler> samplers;
  vk::raii::DescriptorSetLayout gbufferSetLayout{nullptr}, materialSetLayout{nullptr}, lightingSetLayout{nullptr},
      resolveSetLayout{nullptr}, fxaaSetLayout{nullptr};
  vk::raii::PipelineLayout gbufferLayout{nullptr}, lightingLayout{nullptr}, resolveLayout{nullptr}, fxaaLayout{nullptr};
  vk::raii::RenderPass renderPass{nullptr};
  vk::raii::ShaderModule gbufferVertShader{nullptr}, gbufferFragShader{nullptr};
  std::map<GbufferKey, vk::raii::Pipeline> gbufferPipelines;
  vk::raii::ShaderModule lightingShader{nullptr}, resolveShader{nullptr}, fxaaShader{nullptr};
  std::map<LightingKey, vk::raii::Pipeline> lightingPipelines;
  std::map<PostKey, vk::raii::Pipeline> postPipelines;
  Image placeholderTexture;
  vk::raii::QueryPool timestamps{nullptr};
  Buffer frameBuffer, materialBuffer, lightBuffer, counterBuffer;
  std::list<std::pair<const Model*, std::unique_ptr<GpuScene>>> scenes;  // most recent first
  std::unique_ptr<FrameTargets> frameTargets;
  std::mutex mutex;  // one frame at a time: the per-frame buffers are shared
};

Renderer::Impl::Impl(const RendererOptions& opts) : options(opts), vulkan(options.vulkan) {
  const auto& device = vulkan.device();
  pointSampler =
      vk::raii::Sampler(device, vk::SamplerCreateInfo({}, vk::Filter::eNearest, vk::Filter::eNearest, vk::SamplerMipmapMode::eNearest,
                                                      vk::SamplerAddressMode::eClampToEdge, vk::SamplerAddressMode::eClampToEdge,
                                                      vk::SamplerAddressMode::eClampToEdge));
  linearClampSampler =
      vk::raii::Sampler(device, vk::SamplerCreateInfo({}, vk::Filter::eLinear, vk::Filter::eLinear, vk::SamplerMipmapMode::eNearest,
                                                      vk::SamplerAddressMode::eClampToEdge, vk::SamplerAddressMode::eClampToEdge,
                                                      vk::SamplerAddressMode::eClampToEdge));
  using T = vk::DescriptorType;
  using S = vk::ShaderStageFlagBits;
  const auto gfx = S::eVertex | S::eFragment;
  std::vector<vk::DescriptorSetLayoutBinding> gb = {binding(0, T::eUniformBuffer, gfx), binding(1, T::eStorageBuffer, gfx)};
  gbufferSetLayout = vk::raii::DescriptorSetLayout(device, vk::DescriptorSetLayoutCreateInfo({}, gb));
  const auto materialBinding = binding(0, T::eCombinedImageSampler, S::eFragment, gpu::kSlotCount);
  materialSetLayout = vk::raii::DescriptorSetLayout(device, vk::DescriptorSetLayoutCreateInfo({}, materialBinding));
  std::vector<vk::DescriptorSetLayoutBinding> li = {binding(0, T::eUniformBuffer, S::eCompute), binding(1, T::eStorageBuffer, S::eCompute),
                                                    binding(3, T::eStorageBuffer, S::eCompute)};
  li.push_back(binding(4, T::eCombinedImageSampler, S::eCompute));
  for (uint32_t b = 5; b <= 9; ++b) li.push_back(binding(b, T::eStorageImage, S::eCompute));
  li.push_back(binding(10, T::eStorageImage, S::eCompute, kAovCount));
  li.push_back(binding(11, T::eStorageBuffer, S::eCompute));
  lightingSetLayout = vk::raii::DescriptorSetLayout(device, vk::DescriptorSetLayoutCreateInfo({}, li));
  // resolve.comp and fxaa.comp: 0 the input filtered (FXAA only), 1 the output, 2 the input loaded.
  std::vector<vk::DescriptorSetLayoutBinding> post = {binding(1, T::eStorageImage, S::eCompute), binding(2, T::eStorageImage, S::eCompute)};
  resolveSetLayout = vk::raii::DescriptorSetLayout(device, vk::DescriptorSetLayoutCreateInfo({}, post));
  post.push_back(binding(0, T::eCombinedImageSampler, S::eCompute));
  fxaaSetLayout = vk::raii::DescriptorSetLayout(device, vk::DescriptorSetLayoutCreateInfo({}, post));

  vk::PushConstantRange drawRange(S::eFragment, 0, sizeof(gpu::DrawConstants));
  std::array gbufferSets = {*gbufferSetLayout, *materialSetLayout};
  gbufferLayout = vk::raii::PipelineLayout(device, vk::PipelineLayoutCreateInfo({}, gbufferSets, drawRange));
  vk::PushConstantRange outputRange(S::eCompute, 0, sizeof(gpu::OutputConstants));
  lightingLayout = vk::raii::PipelineLayout(device, vk::PipelineLayoutCreateInfo({}, *lightingSetLayout, outputRange));
  resolveLayout = vk::raii::PipelineLayout(device, vk::PipelineLayoutCreateInfo({}, *resolveSetLayout, outputRange));
  fxaaLayout = vk::raii::PipelineLayout(device, vk::PipelineLayoutCreateInfo({}, *fxaaSetLayout, outputRange));

  lightingShader = shaderModule(device, lighting_comp, sizeof(lighting_comp));
  resolveShader = shaderModule(device, resolve_comp, sizeof(resolve_comp));
  fxaaShader = shaderModule(device, fxaa_comp, sizeof(fxaa_comp));
  createGbufferPass();

  placeholderTexture =
      vulkan.createImage({1, 1}, vk::Format::eR8G8B8A8Unorm,
                         vk::ImageUsageFlagBits::eSampled | vk::ImageUsageFlagBits::eTransferDst | vk::ImageUsageFlagBits::eTransferSrc);
  Buffer white = vulkan.createBuffer(4, vk::BufferUsageFlagBits::eTransferSrc);
  std::memset(white.mapped, 0xff, 4);
  vulkan.submitAndWait([&](const vk::raii::CommandBuffer& cmd) {
    vk::ImageMemoryBarrier toDst({}, vk::AccessFlagBits::eTransferWrite, vk::ImageLayout::eUndefined, vk::ImageLayout::eTransferDstOptimal,
                                 VK_QUEUE_FAMILY_IGNORED, VK_QUEUE_FAMILY_IGNORED, *placeholderTexture.image,
                                 {vk::ImageAspectFlagBits::eColor, 0, 1, 0, 1});
    cmd.pipelineBarrier(vk::PipelineStageFlagBits::eTopOfPipe, vk::PipelineStageFlagBits::eTransfer, {}, {}, {}, toDst);
    cmd.copyBufferToImage(*white.buffer, *placeholderTexture.image, vk::ImageLayout::eTransferDstOptimal,
                          vk::BufferImageCopy(0, 0, 0, {vk::ImageAspectFlagBits::eColor, 0, 0, 1}, {0, 0, 0}, {1, 1, 1}));
    vk::ImageMemoryBarrier toRead(vk::AccessFlagBits::eTransferWrite, vk::AccessFlagBits::eShaderRead, vk::ImageLayout::eTransferDstOptimal,
                                  vk::ImageLayout::eShaderReadOnlyOptimal, VK_QUEUE_FAMILY_IGNORED, VK_QUEUE_FAMILY_IGNORED,
                                  *placeholderTexture.image, {vk::ImageAspectFlagBits::eColor, 0, 1, 0, 1});
    cmd.pipelineBarrier(vk::PipelineStageFlagBits::eTransfer, vk::PipelineStageFlagBits::eFragmentShader, {}, {}, {}, toRead);
  });
  timestamps = vk::raii::QueryPool(device, vk::QueryPoolCreateInfo({}, vk::QueryType::eTimestamp, kStampCount));
  counterBuffer = vulkan.createBuffer(sizeof(gpu::Counters), vk::BufferUsageFlagBits::eStorageBuffer);
  frameBuffer = vulkan.createBuffer(sizeof(gpu::FrameData), vk::BufferUsageFlagBits::eUniformBuffer);
}

void Renderer::Impl::createGbufferPass() {
  const auto& device = vulkan.device();
  std::vector<vk::AttachmentDescription> attachments;
  std::vector<vk::AttachmentReference> colorRefs;
  for (uint32_t i = 0; i < kGbufferFormats.size(); ++i) {
    attachments.emplace_back(vk::AttachmentDescriptionFlags{}, kGbufferFormats[i], vk::SampleCountFlagBits::e1,
                             vk::AttachmentLoadOp::eClear, vk::AttachmentStoreOp::eStore, vk::AttachmentLoadOp::eDontCare,
                             vk::AttachmentStoreOp::eDontCare, vk::ImageLayout::eUndefined,
                             vk::ImageLayout::eGeneral);  // the lighting pass loads them as storage images
    colorRefs.emplace_back(i, vk::ImageLayout::eColorAttachmentOptimal);
  }
  attachments.emplace_back(vk::AttachmentDescriptionFlags{}, kDepthFormat, vk::SampleCountFlagBits::e1, vk::AttachmentLoadOp::eClear,
                           vk::AttachmentStoreOp::eStore, vk::AttachmentLoadOp::eDontCare, vk::AttachmentStoreOp::eDontCare,
                           vk::ImageLayout::eUndefined, vk::ImageLayout::eShaderReadOnlyOptimal);
  vk::AttachmentReference depthRef(static_cast<uint32_t>(kGbufferFormats.size()), vk::ImageLayout::eDepthStencilAttachmentOptimal);
  vk::SubpassDescription subpass({}, vk::PipelineBindPoint::eGraphics, {}, colorRefs, {}, &depthRef);
  vk::SubpassDependency toLighting(
      0, VK_SUBPASS_EXTERNAL, vk::PipelineStageFlagBits::eColorAttachmentOutput | vk::PipelineStageFlagBits::eLateFragmentTests,
      vk::PipelineStageFlagBits::eComputeShader,
      vk::AccessFlagBits::eColorAttachmentWrite | vk::AccessFlagBits::eDepthStencilAttachmentWrite, vk::AccessFlagBits::eShaderRead);
  renderPass = vk::raii::RenderPass(device, vk::RenderPassCreateInfo({}, attachments, subpass, toLighting));
  gbufferVertShader = shaderModule(device, gbuffer_vert, sizeof(gbuffer_vert));
  gbufferFragShader = shaderModule(device, gbuffer_frag, sizeof(gbuffer_frag));
}

const vk::raii::Pipeline& Renderer::Impl::gbufferPipeline(const GbufferKey& key) {
  if (auto it = gbufferPipelines.find(key); it != gbufferPipelines.end()) return it->second;
  const std::array<VkBool32, 5> data = {key.textured, key.vertexColor, key.vertexThickness, key.meshTangents, key.derivativeFrame};
  std::array<vk::SpecializationMapEntry, 5> entries;
  for (uint32_t i = 0; i < entries.size(); ++i) entries[i] = vk::SpecializationMapEntry(i, i * 4, 4);
  vk::SpecializationInfo spec(entries, vk::ArrayProxyNoTemporaries<const decltype(data)>(data));
  std::array stages = {vk::PipelineShaderStageCreateInfo({}, vk::ShaderStageFlagBits::eVertex, *gbufferVertShader, "main"),
                       vk::PipelineShaderStageCreateInfo({}, vk::ShaderStageFlagBits::eFragment, *gbufferFragShader, "main", &spec)};
  vk::VertexInputBindingDescription vertexBinding(0, sizeof(Vertex), vk::VertexInputRate::eVertex);
  std::array attributes = {vk::VertexInputAttributeDescription(0, 0, vk::Format::eR32G32B32Sfloat, offsetof(Vertex, position)),
                           vk::VertexInputAttributeDescription(1, 0, vk::Format::eR32G32B32Sfloat, offsetof(Vertex, normal)),
                           vk::VertexInputAttributeDescription(2, 0, vk::Format::eR32G32B32A32Sfloat, offsetof(Vertex, tangent)),
                           vk::VertexInputAttributeDescription(3, 0, vk::Format::eR32G32Sfloat, offsetof(Vertex, uv0)),
                           vk::VertexInputAttributeDescription(4, 0, vk::Format::eR32G32Sfloat, offsetof(Vertex, uv1)),
                           vk::VertexInputAttributeDescription(5, 0, vk::Format::eR32G32B32A32Sfloat, offsetof(Vertex, color)),
                           vk::VertexInputAttributeDescription(6, 0, vk::Format::eR32G32B32Sfloat, offsetof(Vertex, thickness))};
  vk::PipelineVertexInputStateCreateInfo vertexInput({}, vertexBinding, attributes);
  vk::PipelineInputAssemblyStateCreateInfo assembly({}, vk::PrimitiveTopology::eTriangleList);
  vk::PipelineViewportStateCreateInfo viewport({}, 1, nullptr, 1, nullptr);
  vk::PipelineRasterizationStateCreateInfo raster({}, false, false, vk::PolygonMode::eFill, vk::CullModeFlagBits::eBack,
                                                  vk::FrontFace::eCounterClockwise, false, 0, 0, 0, 1.0f);
  vk::PipelineMultisampleStateCreateInfo multisample({}, vk::SampleCountFlagBits::e1);
  // Reversed Z: nearer is greater.
  vk::PipelineDepthStencilStateCreateInfo depth({}, true, true, vk::CompareOp::eGreater);
  std::vector<vk::PipelineColorBlendAttachmentState> blends(kGbufferFormats.size());
  for (auto& b : blends)
    b.colorWriteMask =
        vk::ColorComponentFlagBits::eR | vk::ColorComponentFlagBits::eG | vk::ColorComponentFlagBits::eB | vk::ColorComponentFlagBits::eA;
  vk::PipelineColorBlendStateCreateInfo blend({}, false, vk::LogicOp::eCopy, blends);
  std::array dynamic = {vk::DynamicState::eViewport, vk::DynamicState::eScissor, vk::DynamicState::eCullMode};
  vk::PipelineDynamicStateCreateInfo dynamicState({}, dynamic);
  vk::GraphicsPipelineCreateInfo info({}, stages, &vertexInput, &assembly, nullptr, &viewport, &raster, &multisample, &depth, &blend,
                                      &dynamicState, *gbufferLayout, *renderPass, 0);
  return gbufferPipelines.emplace(key, vk::raii::Pipeline(vulkan.device(), nullptr, info)).first->second;
}

const vk::raii::Pipeline& Renderer::Impl::lightingPipeline(const LightingKey& key) {
  if (auto it = lightingPipelines.find(key); it != lightingPipelines.end()) return it->second;
  struct {
    int32_t lights;
    VkBool32 translucency, aovs;
    int32_t tonemap, output;
  } data{key.lights, key.translucency, key.aovs, key.tonemap, key.output};
  std::array<vk::SpecializationMapEntry, 5> entries;
  for (uint32_t i = 0; i < entries.size(); ++i) entries[i] = vk::SpecializationMapEntry(i, i * 4, 4);
  vk::SpecializationInfo spec(entries, vk::ArrayProxyNoTemporaries<const decltype(data)>(data));
  vk::ComputePipelineCreateInfo info(
      {}, vk::PipelineShaderStageCreateInfo({}, vk::ShaderStageFlagBits::eCompute, *lightingShader, "main", &spec), *lightingLayout);
  return lightingPipelines.emplace(key, vk::raii::Pipeline(vulkan.device(), nullptr, info)).first->second;
}

const vk::raii::Pipeline& Renderer::Impl::postPipeline(const PostKey& key) {
  if (auto it = postPipelines.find(key); it != postPipelines.end()) return it->second;
  const int32_t tonemap = key.tonemap;
  vk::SpecializationMapEntry entry(0, 0, 4);
  vk::SpecializationInfo spec(1, &entry, sizeof(tonemap), &tonemap);
  vk::ComputePipelineCreateInfo info(
      {}, vk::PipelineShaderStageCreateInfo({}, vk::ShaderStageFlagBits::eCompute, key.fxaa ? *fxaaShader : *resolveShader, "main", &spec),
      key.fxaa ? *fxaaLayout : *resolveLayout);
  return postPipelines.emplace(key, vk::raii::Pipeline(vulkan.device(), nullptr, info)).first->second;
}

const vk::raii::Sampler& Renderer::Impl::sampler(const SamplerState& s) {
  if (auto it = samplers.find({s}); it != samplers.end()) return it->second;
  const bool mips = mipmapped(s.minFilter);
  vk::SamplerCreateInfo info({}, filterOf(s.magFilter, vk::Filter::eLinear), filterOf(s.minFilter, vk::Filter::eLinear),
                             mipmapOf(s.minFilter), wrapOf(s.wrapS), wrapOf(s.wrapT), vk::SamplerAddressMode::eRepeat, 0.0f, false, 1.0f,
                             false, vk::CompareOp::eNever, 0.0f, mips ? VK_LOD_CLAMP_NONE : 0.25f);
  return samplers.emplace(SamplerKey{s}, vk::raii::Sampler(vulkan.device(), info)).first->second;
}

GpuScene& Renderer::Impl::gpuScene(const std::shared_ptr<const Model>& model, bool& reused) {
  for (auto it = scenes.begin(); it != scenes.end(); ++it)
    if (it->first == model.get() && &it->second->model() == model.get()) {
      scenes.splice(scenes.begin(), scenes, it);
      reused = true;
      return *scenes.front().second;
    }
  reused = false;
  scenes.emplace_front(model.get(), std::make_unique<GpuScene>(vulkan, model));
  while (scenes.size() > std::max<size_t>(1, options.gpuSceneCacheEntries)) scenes.pop_back();
  return *scenes.front().second;
}

FrameTargets& Renderer::Impl::targets(vk::Extent2D internal, vk::Extent2D output, bool aovs, bool fxaa) {
  if (frameTargets && frameTargets->internal == internal && frameTargets->output == output && frameTargets->aovs == aovs &&
      frameTargets->fxaa == fxaa)
    return *frameTargets;
  frameTargets.reset();
  auto t = std::make_unique<FrameTargets>();
  t->internal = internal;
  t->output = output;
  t->aovs = aovs;
  t->fxaa = fxaa;
  using U = vk::ImageUsageFlagBits;
  t->depth = vulkan.createImage(internal, kDepthFormat, U::eDepthStencilAttachment | U::eSampled, 1, vk::ImageAspectFlagBits::eDepth);
  for (size_t i = 0; i < kGbufferFormats.size(); ++i)
    t->gbuffer[i] = vulkan.createImage(internal, kGbufferFormats[i], U::eColorAttachment | U::eStorage);
  if (internal != output) t->radiance = vulkan.createImage(internal, kHdrFormat, U::eStorage);  // SSAA's samples
  if (fxaa) t->resolved = vulkan.createImage(output, kHdrFormat, U::eStorage | U::eSampled);
  t->final = vulkan.createImage(output, kHdrFormat, U::eStorage | U::eTransferSrc);
  const vk::Extent2D aovExtent = aovs ? internal : vk::Extent2D(1, 1);
  for (int i = 0; i < (aovs ? kAovCount : 1); ++i)
    t->aovImages.push_back(vulkan.createImage(aovExtent, kHdrFormat, U::eStorage | U::eTransferSrc));
  std::vector<vk::ImageView> views;
  for (const Image& g : t->gbuffer) views.push_back(*g.view);
  views.push_back(*t->depth.view);
  t->framebuffer =
      vk::raii::Framebuffer(vulkan.device(), vk::FramebufferCreateInfo({}, *renderPass, views, internal.width, internal.height, 1));
  t->finalReadback = vulkan.createBuffer(size_t(output.width) * output.height * 16, vk::BufferUsageFlagBits::eTransferDst);
  if (aovs)
    for (int i = 0; i < kAovCount; ++i)
      t->aovReadback.push_back(vulkan.createBuffer(size_t(internal.width) * internal.height * 16, vk::BufferUsageFlagBits::eTransferDst));
  frameTargets = std::move(t);
  return *frameTargets;
}

void Renderer::Impl::ensureBuffer(Buffer& b, size_t bytes, vk::BufferUsageFlags usage) {
  if (!*b.buffer || b.size < bytes) b = vulkan.createBuffer(std::max<size_t>(bytes, 2 * b.size), usage);
}

gpu::TextureSlot Renderer::Impl::textureSlot(GpuScene& gpu, const TextureRef& ref, bool srgb) {
  gpu::TextureSlot slot;
  if (!ref) return slot;
  const Model& model = gpu.model();
  const ModelTexture& tex = model.textures[ref.texture];
  const ModelImage& image = model.images[tex.image];
  const std::string key = "gltf:" + std::to_string(tex.image) + (srgb ? ":srgb" : ":linear");
  slot.indexTexCoord = {
      gpu.texture(
          key, srgb, tex.sampler, [&]() -> const std::vector<uint8_t>& { return image.encoded; }, image.name, options.textureLimits),
      ref.texCoord, 0, 0};
  slot.uvRow0 = row(ref.uvTransform, 0);
  slot.uvRow1 = row(ref.uvTransform, 1);
  return slot;
}

std::vector<gpu::MaterialData> Renderer::Impl::materialTable(GpuScene& gpu, const ResolvedScene& scene, const FileResolver& files) {
  const Model& model = gpu.model();
  const std::vector<bool> drawn = model.drawnMaterials();
  std::vector<gpu::MaterialData> table(model.materials.size());
  for (size_t i = 0; i < model.materials.size(); ++i) {
    if (!drawn[i]) continue;  // textures of materials nobody draws are never decoded
    const Material& m = scene.materials[i].base;
    gpu::MaterialData& d = table[i];
    d.baseColorFactor = m.baseColorFactor;
    d.emissive = glm::vec4(m.emissiveFactor * m.emissiveStrength, m.alphaMode == AlphaMode::Opaque ? -1.0f : m.alphaCutoff);
    d.pbr = {m.metallicFactor, m.roughnessFactor, m.normalScale, m.occlusionStrength};
    d.volume.y = m.doubleSided ? 1.0f : 0.0f;
    d.slots[gpu::kSlotBaseColor] = textureSlot(gpu, m.baseColor, true);
    d.slots[gpu::kSlotMetallicRoughness] = textureSlot(gpu, m.metallicRoughness, false);
    d.slots[gpu::kSlotNormal] = textureSlot(gpu, m.normal, false);
    d.slots[gpu::kSlotOcclusion] = textureSlot(gpu, m.occlusion, false);
    d.slots[gpu::kSlotEmissive] = textureSlot(gpu, m.emissive, true);
    const auto& t = scene.materials[i].translucency;
    if (!t) continue;
    d.translucency = {t->power, t->distortion, t->ambient, t->scale};
    d.tint = glm::vec4(glm::vec3(t->tint), 0);
    switch (t->thickness) {
      case ThicknessKind::Constant:
        d.tint.w = gpu::kThicknessConstant;
        d.thickness = glm::vec4(glm::vec3(t->constant), 0);
        break;
      case ThicknessKind::Vertex: d.tint.w = gpu::kThicknessVertex; break;
      case ThicknessKind::Volume:
        d.tint.w = gpu::kThicknessVolume;
        d.thickness = glm::vec4(m.volume->attenuationColor, m.volume->thicknessFactor);
        d.volume.x = m.volume->attenuationDistance;
        d.slots[gpu::kSlotThickness] = textureSlot(gpu, t->texture, false);
        break;
      case ThicknessKind::Texture:
        d.tint.w = gpu::kThicknessTexture;
        if (t->sceneTextureUri.empty()) {
          d.slots[gpu::kSlotThickness] = textureSlot(gpu, t->texture, false);
        } else {
          std::vector<uint8_t> bytes;
          const int index = gpu.texture(
              "scene:" + t->sceneTextureUri, false, SamplerState{},
              [&]() -> const std::vector<uint8_t>& { return bytes = files.read(t->sceneTextureUri); }, t->sceneTextureUri,
              options.textureLimits);
          d.slots[gpu::kSlotThickness].indexTexCoord = {index, t->sceneTexCoord, 0, 0};
        }
        break;
      case ThicknessKind::Bake:
        throw InputError(t->pointer.empty() ? "/materials" : t->pointer,
                         "material '" + m.name +
                             "' needs a baked thickness, and this build of lucent cannot bake yet; "
                             "give the translucency a thickness {\"value\": ...} or {\"texture\": ...}",
                         InputErrorKind::Unrenderable);
    }
  }
  return table;
}

RenderedFrame Renderer::Impl::render(const std::shared_ptr<const Model>& model, const ResolvedScene& scene, const FileResolver& files,
                                     const Cancellation& cancel) {
  std::lock_guard lock(mutex);
  cancel.check();  // it may have waited for the device
  const auto start = Clock::now();
  RenderedFrame out;
  RenderStats& stats = out.stats;
  const OutputDescription& o = scene.output;
  const bool ssaa = o.antialias == Antialias::Ssaa4;
  const bool fxaa = o.antialias == Antialias::Fxaa;
  const bool aovs = !o.aovs.empty();
  const bool translucency = scene.anyTranslucent();
  const vk::Extent2D output(o.width, o.height);
  const vk::Extent2D internal(o.width * (ssaa ? 2 : 1), o.height * (ssaa ? 2 : 1));

  // ---- upload: geometry once per model, textures once per use, the small tables every frame
  GpuScene& gpu = gpuScene(model, stats.gpuSceneReused);
  std::vector<gpu::MaterialData> materials = materialTable(gpu, scene, files);
  stats.decodedTextureBytes = gpu.decodedTextureBytes();
  std::vector<gpu::LightData> lights;
  for (const Light& l : scene.lights) {
    const float type = l.type == LightType::Directional ? 0.0f : l.type == LightType::Point ? 1.0f : 2.0f;
    lights.push_back({glm::vec4(glm::vec3(l.position), type), glm::vec4(glm::vec3(l.direction), l.range),
                      glm::vec4(glm::vec3(l.radiantColor), l.translucencyScale), glm::vec4(l.cosOuter, l.cosInner, 0, 0)});
  }
  if (lights.empty()) lights.push_back({});  // keeps the buffer non-empty; LIGHT_COUNT stays 0
  ensureBuffer(materialBuffer, materials.size() * sizeof(gpu::MaterialData), vk::BufferUsageFlagBits::eStorageBuffer);
  std::memcpy(materialBuffer.mapped, materials.data(), materials.size() * sizeof(gpu::MaterialData));
  ensureBuffer(lightBuffer, lights.size() * sizeof(gpu::LightData), vk::BufferUsageFlagBits::eStorageBuffer);
  std::memcpy(lightBuffer.mapped, lights.data(), lights.size() * sizeof(gpu::LightData));
  Camera camera = scene.camera;
  camera.width = internal.width;
  camera.height = internal.height;
  const glm::dmat4 viewProjection = camera.viewProjection();
  gpu::FrameData frame{glm::mat4(viewProjection),
                       glm::mat4(glm::inverse(viewProjection)),
                       glm::vec4(glm::vec3(camera.eye), camera.projection == Projection::Orthographic ? 1.0f : 0.0f),
                       glm::vec4(glm::vec3(camera.forward), 0),
                       glm::vec4(glm::vec3(scene.ambient), static_cast<float>(scene.minLightDistance * scene.minLightDistance)),
                       glm::uvec4(internal.width, internal.height, scene.lights.size(), 0)};
  std::memcpy(frameBuffer.mapped, &frame, sizeof(frame));
  std::memset(counterBuffer.mapped, 0, sizeof(gpu::Counters));
  FrameTargets& t = targets(internal, output, aovs, fxaa);
  stats.uploadMs = msSince(start);
  cancel.check();  // the last point before the frame is submitted

  // ---- descriptors
  const auto& device = vulkan.device();
  const uint32_t materialCount = static_cast<uint32_t>(materials.size());
  std::array poolSizes = {vk::DescriptorPoolSize(vk::DescriptorType::eUniformBuffer, 2),
                          vk::DescriptorPoolSize(vk::DescriptorType::eStorageBuffer, 4),
                          vk::DescriptorPoolSize(vk::DescriptorType::eCombinedImageSampler, materialCount * gpu::kSlotCount + 8),
                          vk::DescriptorPoolSize(vk::DescriptorType::eStorageImage, kAovCount + 9)};
  vk::raii::DescriptorPool pool(
      device, vk::DescriptorPoolCreateInfo(vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet, 4 + materialCount, poolSizes));
  std::vector<vk::DescriptorSetLayout> setLayouts = {*gbufferSetLayout, *lightingSetLayout, *resolveSetLayout, *fxaaSetLayout};
  setLayouts.resize(4 + materialCount, *materialSetLayout);
  vk::raii::DescriptorSets sets(device, vk::DescriptorSetAllocateInfo(*pool, setLayouts));
  const vk::DescriptorSet gbufferSet = *sets[0], lightingSet = *sets[1], resolveSet = *sets[2], fxaaSet = *sets[3];
  auto materialSet = [&](int material) { return *sets[4 + material]; };

  vk::DescriptorBufferInfo frameInfo(*frameBuffer.buffer, 0, sizeof(gpu::FrameData));
  vk::DescriptorBufferInfo materialInfo(*materialBuffer.buffer, 0, VK_WHOLE_SIZE);
  vk::DescriptorBufferInfo lightInfo(*lightBuffer.buffer, 0, VK_WHOLE_SIZE);
  vk::DescriptorBufferInfo counterInfo(*counterBuffer.buffer, 0, VK_WHOLE_SIZE);
  // Each material's textures by slot; the placeholder (white) where it has none.
  std::vector<vk::DescriptorImageInfo> textureInfos(materials.size() * gpu::kSlotCount);
  for (size_t m = 0; m < materials.size(); ++m)
    for (int slot = 0; slot < gpu::kSlotCount; ++slot) {
      const int index = materials[m].slots[slot].indexTexCoord.x;
      textureInfos[m * gpu::kSlotCount + slot] =
          index < 0 ? vk::DescriptorImageInfo(*sampler({}), *placeholderTexture.view, vk::ImageLayout::eShaderReadOnlyOptimal)
                    : vk::DescriptorImageInfo(*sampler(gpu.textures()[index].sampler), *gpu.textures()[index].image.view,
                                              vk::ImageLayout::eShaderReadOnlyOptimal);
    }
  // Which pass ends at the output pixel: the lighting pass itself, unless SSAA's resolve or
  // FXAA follows it (output.glsl's OUTPUT_*).
  const Image& lit = ssaa ? t.radiance : fxaa ? t.resolved : t.final;
  const gpu::LitOutput litOutput = ssaa ? gpu::kOutputRadiance : fxaa ? gpu::kOutputDisplay : gpu::kOutputFinal;
  auto storage = [](const Image& img) { return vk::DescriptorImageInfo(nullptr, *img.view, vk::ImageLayout::eGeneral); };
  const vk::DescriptorImageInfo depthInfo(*pointSampler, *t.depth.view, vk::ImageLayout::eShaderReadOnlyOptimal);
  std::vector<vk::DescriptorImageInfo> aovStorage;
  for (int i = 0; i < kAovCount; ++i) aovStorage.push_back(storage(t.aovImages[aovs ? i : 0]));
  const std::array litInfos = {storage(t.gbuffer[0]), storage(t.gbuffer[1]), storage(t.gbuffer[2]), storage(t.gbuffer[3]), storage(lit)};
  using T = vk::DescriptorType;
  std::vector<vk::WriteDescriptorSet> writes = {
      {gbufferSet, 0, 0, T::eUniformBuffer, {}, frameInfo},     {gbufferSet, 1, 0, T::eStorageBuffer, {}, materialInfo},
      {lightingSet, 0, 0, T::eUniformBuffer, {}, frameInfo},    {lightingSet, 1, 0, T::eStorageBuffer, {}, materialInfo},
      {lightingSet, 3, 0, T::eStorageBuffer, {}, lightInfo},    {lightingSet, 4, 0, T::eCombinedImageSampler, depthInfo},
      {lightingSet, 5, 0, T::eStorageImage, litInfos},          {lightingSet, 10, 0, T::eStorageImage, aovStorage},
      {lightingSet, 11, 0, T::eStorageBuffer, {}, counterInfo},
  };
  for (uint32_t m = 0; m < materialCount; ++m)
    writes.push_back({materialSet(m), 0, 0, T::eCombinedImageSampler,
                      vk::ArrayProxyNoTemporaries<const vk::DescriptorImageInfo>(gpu::kSlotCount, &textureInfos[m * gpu::kSlotCount])});
  const vk::DescriptorImageInfo radianceInfo = storage(t.radiance), resolvedInfo = storage(t.resolved), finalInfo = storage(t.final);
  const vk::DescriptorImageInfo resolvedFiltered(*linearClampSampler, *t.resolved.view, vk::ImageLayout::eGeneral);
  if (ssaa) {
    writes.push_back({resolveSet, 1, 0, T::eStorageImage, finalInfo});
    writes.push_back({resolveSet, 2, 0, T::eStorageImage, radianceInfo});
  }
  if (fxaa) {
    writes.push_back({fxaaSet, 0, 0, T::eCombinedImageSampler, resolvedFiltered});
    writes.push_back({fxaaSet, 1, 0, T::eStorageImage, finalInfo});
    writes.push_back({fxaaSet, 2, 0, T::eStorageImage, resolvedInfo});
  }
  device.updateDescriptorSets(writes, {});

  const int tonemap = o.resolvedFormat() == ImageFormat::Exr ? 3 : static_cast<int>(o.tonemap);
  const vk::raii::Pipeline& lighting = lightingPipeline({static_cast<int>(scene.lights.size()), translucency, aovs, tonemap, litOutput});
  const vk::raii::Pipeline* resolvePipeline = ssaa ? &postPipeline({tonemap, false}) : nullptr;
  const vk::raii::Pipeline* fxaaPipeline = fxaa ? &postPipeline({tonemap, true}) : nullptr;
  gpu::OutputConstants outputConstants{glm::vec4(o.background), static_cast<float>(std::exp2(o.exposure))};

  // ---- record one command buffer for the whole frame
  const auto recordStart = Clock::now();
  vulkan.submitAndWait([&](const vk::raii::CommandBuffer& cmd) {
    using S = vk::PipelineStageFlagBits;
    using A = vk::AccessFlagBits;
    cmd.resetQueryPool(*timestamps, 0, kStampCount);
    cmd.writeTimestamp(S::eTopOfPipe, *timestamps, kStampStart);
    // Storage images start each frame in GENERAL; their old contents are not needed.
    std::vector<vk::ImageMemoryBarrier> toGeneral;
    auto general = [&](const Image& img) {
      toGeneral.emplace_back(vk::AccessFlags{}, A::eShaderWrite, vk::ImageLayout::eUndefined, vk::ImageLayout::eGeneral,
                             VK_QUEUE_FAMILY_IGNORED, VK_QUEUE_FAMILY_IGNORED, *img.image,
                             vk::ImageSubresourceRange(vk::ImageAspectFlagBits::eColor, 0, 1, 0, 1));
    };
    if (ssaa) general(t.radiance);
    if (fxaa) general(t.resolved);
    general(t.final);
    for (const Image& a : t.aovImages) general(a);
    cmd.pipelineBarrier(S::eTopOfPipe | S::eTransfer, S::eComputeShader, {}, {}, {}, toGeneral);

    // G-buffer
    std::array<vk::ClearValue, 5> clears;
    for (int i = 0; i < 4; ++i) clears[i].color = vk::ClearColorValue(std::array<float, 4>{0, 0, 0, 0});
    clears[4].depthStencil = vk::ClearDepthStencilValue(0.0f, 0);  // reversed Z: 0 is infinitely far
    cmd.beginRenderPass(vk::RenderPassBeginInfo(*renderPass, *t.framebuffer, vk::Rect2D({0, 0}, internal), clears),
                        vk::SubpassContents::eInline);
    // Negative height: y up in NDC, as in glTF and the projection matrices.
    cmd.setViewport(0, vk::Viewport(0, float(internal.height), float(internal.width), -float(internal.height), 0, 1));
    cmd.setScissor(0, vk::Rect2D({0, 0}, internal));
    cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *gbufferLayout, 0, gbufferSet, {});
    cmd.bindVertexBuffers(0, *gpu.vertices().buffer, vk::DeviceSize(0));
    cmd.bindIndexBuffer(*gpu.indices().buffer, 0, vk::IndexType::eUint32);
    std::optional<GbufferKey> bound;
    for (const Primitive& p : model->primitives) {
      const Material& m = scene.materials[p.material].base;
      const GbufferKey key = gbufferKey(p, materials[p.material]);
      if (key != bound) {
        cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, *gbufferPipeline(key));
        bound = key;
      }
      cmd.setCullMode(m.doubleSided ? vk::CullModeFlagBits::eNone : vk::CullModeFlagBits::eBack);
      cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *gbufferLayout, 1, materialSet(p.material), {});
      gpu::DrawConstants draw{p.material};
      cmd.pushConstants<gpu::DrawConstants>(*gbufferLayout, vk::ShaderStageFlagBits::eFragment, 0, draw);
      cmd.drawIndexed(p.indexCount, 1, p.firstIndex, 0, 0);
    }
    cmd.endRenderPass();
    cmd.writeTimestamp(S::eBottomOfPipe, *timestamps, kStampGbuffer);

    // Lighting
    // The compute passes run 8x8 workgroups: 16x16 ones cost llvmpipe's lighting pass ~20 % more.
    const auto groups = [](vk::Extent2D e) { return std::pair((e.width + 7) / 8, (e.height + 7) / 8); };
    cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *lighting);
    cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *lightingLayout, 0, lightingSet, {});
    cmd.pushConstants<gpu::OutputConstants>(*lightingLayout, vk::ShaderStageFlagBits::eCompute, 0, outputConstants);
    auto [lx, ly] = groups(internal);
    cmd.dispatch(lx, ly, 1);
    cmd.writeTimestamp(S::eComputeShader, *timestamps, kStampLighting);

    // SSAA resolve, FXAA: each reads what the pass before wrote.
    auto postPass = [&](const vk::raii::Pipeline& pipeline, const vk::raii::PipelineLayout& layout, vk::DescriptorSet set) {
      vk::MemoryBarrier written(A::eShaderWrite, A::eShaderRead);
      cmd.pipelineBarrier(S::eComputeShader, S::eComputeShader, {}, written, {}, {});
      cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *pipeline);
      cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *layout, 0, set, {});
      cmd.pushConstants<gpu::OutputConstants>(*layout, vk::ShaderStageFlagBits::eCompute, 0, outputConstants);
      auto [ox, oy] = groups(output);
      cmd.dispatch(ox, oy, 1);
    };
    if (resolvePipeline) postPass(*resolvePipeline, resolveLayout, resolveSet);
    if (fxaaPipeline) postPass(*fxaaPipeline, fxaaLayout, fxaaSet);
    cmd.writeTimestamp(S::eComputeShader, *timestamps, kStampPost);

    // Read-back
    std::vector<vk::ImageMemoryBarrier> toCopy;
    auto transferSource = [&](const Image& img) {
      toCopy.emplace_back(A::eShaderWrite, A::eTransferRead, vk::ImageLayout::eGeneral, vk::ImageLayout::eTransferSrcOptimal,
                          VK_QUEUE_FAMILY_IGNORED, VK_QUEUE_FAMILY_IGNORED, *img.image,
                          vk::ImageSubresourceRange(vk::ImageAspectFlagBits::eColor, 0, 1, 0, 1));
    };
    transferSource(t.final);
    if (aovs)
      for (const Image& a : t.aovImages) transferSource(a);
    cmd.pipelineBarrier(S::eComputeShader, S::eTransfer, {}, {}, {}, toCopy);
    auto copy = [&](const Image& img, const Buffer& buffer) {
      cmd.copyImageToBuffer(
          *img.image, vk::ImageLayout::eTransferSrcOptimal, *buffer.buffer,
          vk::BufferImageCopy(0, 0, 0, {vk::ImageAspectFlagBits::eColor, 0, 0, 1}, {0, 0, 0}, vk::Extent3D(img.extent, 1)));
    };
    copy(t.final, t.finalReadback);
    if (aovs)
      for (int i = 0; i < kAovCount; ++i) copy(t.aovImages[i], t.aovReadback[i]);
    vk::MemoryBarrier toHost(A::eTransferWrite, A::eHostRead);
    cmd.pipelineBarrier(S::eTransfer, S::eHost, {}, toHost, {}, {});
    cmd.writeTimestamp(S::eTransfer, *timestamps, kStampReadback);
  });
  const double frameMs = msSince(recordStart);

  // ---- stage timings from the timestamps, counters, and the images
  auto [result, stamps] = timestamps.getResults<uint64_t>(0, kStampCount, kStampCount * sizeof(uint64_t), sizeof(uint64_t),
                                                          vk::QueryResultFlagBits::e64 | vk::QueryResultFlagBits::eWait);
  if (result == vk::Result::eSuccess) {
    const double ns = vulkan.timestampPeriodNs() * 1e-6;
    stats.gbufferMs = (stamps[kStampGbuffer] - stamps[kStampStart]) * ns;
    stats.lightingMs = (stamps[kStampLighting] - stamps[kStampGbuffer]) * ns;
    stats.postMs = (stamps[kStampPost] - stamps[kStampLighting]) * ns;
    stats.readbackMs = (stamps[kStampReadback] - stamps[kStampPost]) * ns;
  } else {
    stats.gbufferMs = frameMs;
  }
  const auto* counters = static_cast<const gpu::Counters*>(counterBuffer.mapped);
  stats.tilesShaded = counters->tilesShaded;
  stats.tilesTranslucent = counters->tilesTranslucent;
  stats.lightTilePairs = counters->lightTilePairs;
  stats.lights = static_cast<uint32_t>(scene.lights.size());
  stats.translucencyPath = translucency;

  out.width = o.width;
  out.height = o.height;
  const float* px = static_cast<const float*>(t.finalReadback.mapped);
  out.rgba.assign(px, px + size_t(o.width) * o.height * 4);
  for (size_t i = 0; i < o.aovs.size(); ++i) {
    const float* a = static_cast<const float*>(t.aovReadback[static_cast<int>(o.aovs[i])].mapped);
    std::vector<float> layer(size_t(o.width) * o.height * 4);
    if (!ssaa) {
      layer.assign(a, a + layer.size());
    } else {
      // AOVs are box-filtered like the beauty; normals are renormalised.
      for (int y = 0; y < o.height; ++y)
        for (int x = 0; x < o.width; ++x)
          for (int c = 0; c < 4; ++c) {
            float sum = 0;
            for (int s = 0; s < 4; ++s) sum += a[((size_t(2 * y + s / 2) * internal.width) + 2 * x + s % 2) * 4 + c];
            layer[(size_t(y) * o.width + x) * 4 + c] = sum * 0.25f;
          }
      if (o.aovs[i] == Aov::Normal)
        for (size_t p = 0; p < layer.size(); p += 4) {
          glm::vec3 n(layer[p], layer[p + 1], layer[p + 2]);
          const float len = glm::length(n);
          if (len > 0)
            for (int c = 0; c < 3; ++c) layer[p + c] /= len;
        }
    }
    out.aovs.emplace_back(o.aovs[i], std::move(layer));
  }
  stats.totalMs = msSince(start);
  return out;
}

Renderer::Renderer(const RendererOptions& options) : impl_(std::make_unique<Impl>(options)) {}
Renderer::~Renderer() = default;

RenderedFrame Renderer::render(const std::shared_ptr<const Model>& model, const ResolvedScene& scene, const FileResolver& files,
                               const Cancellation& cancel) {
  return impl_->render(model, scene, files, cancel);
}

const VulkanContext& Renderer::vulkan() const { return impl_->vulkan; }

}  // namespace lucent
