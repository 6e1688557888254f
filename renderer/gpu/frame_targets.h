#pragma once
// FrameTargets: the images one frame renders into and the host-visible buffers it is read
// back through, kept between frames of the same shape.
#include <array>
#include <bit>
#include <vector>

#include <vulkan/vulkan_raii.hpp>

#include "gpu/frame_reuse.h"
#include "gpu/gpu_types.h"
#include "gpu/vulkan_context.h"

namespace lucent {

// How wide the G-buffer's targets are, chosen per frame by what its output needs (docs/shading.md,
// "Precision"): Display, compact targets whose error stays under half a step of an 8-bit
// file after the display transform; Float, 32-bit float targets for float outputs and AOVs,
// which carry the material inputs to the lighting pass unrounded.
enum class GbufferPrecision { Display, Float };

// The G-buffer's formats (gbuffer.frag says what each target holds): gb0-gb3, then the
// targets its layers take (GBUFFER_LAYER_TARGETS; layerTarget says which), each in a frame that
// has that many layers (FrameShape::layers).
inline constexpr uint32_t kBaseGbufferTargets = 4;
inline constexpr uint32_t kGbufferTargets = kBaseGbufferTargets + gpu::GBUFFER_LAYER_TARGETS;
using GbufferFormats = std::array<vk::Format, kGbufferTargets>;
inline constexpr GbufferFormats kDisplayGbufferFormats = {
    vk::Format::eR16G16B16A16Unorm, vk::Format::eR16G16B16A16Unorm, vk::Format::eR16G16B16A16Sfloat, vk::Format::eR16G16B16A16Sfloat,
    vk::Format::eR16G16B16A16Unorm, vk::Format::eR16G16B16A16Unorm, vk::Format::eR16G16B16A16Unorm,  vk::Format::eR16G16B16A16Unorm};
inline constexpr GbufferFormats kFloatGbufferFormats = {
    vk::Format::eR32G32B32A32Sfloat, vk::Format::eR32G32B32A32Sfloat, vk::Format::eR32G32B32A32Sfloat, vk::Format::eR32G32B32A32Sfloat,
    vk::Format::eR32G32B32A32Sfloat, vk::Format::eR32G32B32A32Sfloat, vk::Format::eR32G32B32A32Sfloat, vk::Format::eR32G32B32A32Sfloat};
// Whether a G-buffer with `layers` (bit GBUFFER_LAYER_* set) has that layer.
constexpr bool hasLayer(uint32_t layers, int layer) { return (layers >> layer) & 1u; }
// The layer target a layer takes (0 is the target after gb3): the layers before it that the
// frame has; -1 where the frame lacks it. The shaders' *_TARGET specialisation constants.
constexpr int layerTarget(uint32_t layers, int layer) {
  return hasLayer(layers, layer) ? std::popcount(layers & ((1u << layer) - 1u)) : -1;
}
// Whether the G-buffer has target i: gb0-gb3, and one a layer for as many layers as it has.
constexpr bool hasGbufferTarget(uint32_t layers, uint32_t i) {
  return i < kBaseGbufferTargets + static_cast<uint32_t>(std::popcount(layers));
}
// The layers a frame's surfaces need, within its targets: where they need more than
// GBUFFER_LAYER_TARGETS, the last (by GBUFFER_LAYER_*) are left out.
constexpr uint32_t fittedLayers(uint32_t needed) {
  while (std::popcount(needed) > gpu::GBUFFER_LAYER_TARGETS) needed &= ~(1u << (31 - std::countl_zero(needed)));
  return needed;
}
constexpr const GbufferFormats& gbufferFormats(GbufferPrecision p) {
  return p == GbufferPrecision::Float ? kFloatGbufferFormats : kDisplayGbufferFormats;
}
// The G-buffer's depth, reversed Z.
inline constexpr vk::Format kDepthFormat = vk::Format::eD32Sfloat;
// Radiance, display colour and AOVs: 32-bit float RGBA.
inline constexpr vk::Format kHdrFormat = vk::Format::eR32G32B32A32Sfloat;

struct FrameShape {
  vk::Extent2D internal, output;  // internal: the output's, or twice it for SSAA
  uint32_t aovs = 0;              // bit AOV_* set: that AOV is written and read back (scene.md "aovs")
  bool fxaa = false;
  bool blended = false;  // the forward pass draws blended surfaces over the lit image
  GbufferPrecision precision = GbufferPrecision::Display;
  // The G-buffer's layers, bit GBUFFER_LAYER_* set: those a surface it draws needs
  // (MaterialData::layers), fitted to its targets (fittedLayers). A frame without a layer costs
  // what it did before layers existed.
  uint32_t layers = 0;

  bool ssaa() const { return internal != output; }
  bool writes(int aov) const { return (aovs >> aov) & 1u; }
  // The resolve runs: after SSAA, or after blended surfaces (which need radiance to blend over).
  bool resolve() const { return ssaa() || blended; }
  // How far the lighting pass goes towards the output pixel (OUTPUT_*): radiance when the
  // resolve follows, display colour when FXAA alone does, else the output pixel itself.
  int litOutput() const { return resolve() ? gpu::OUTPUT_RADIANCE : fxaa ? gpu::OUTPUT_DISPLAY : gpu::OUTPUT_FINAL; }
  bool operator==(const FrameShape&) const = default;
};

struct FrameTargets {
  // `gbufferPass` and `forwardPass` are the render passes the framebuffers are made for.
  FrameTargets(const VulkanContext& vulkan, const vk::raii::RenderPass& gbufferPass, const vk::raii::RenderPass& forwardPass,
               const FrameShape& shape);

  // The image the lighting pass writes, as litOutput() says: SSAA's samples, FXAA's input, or
  // the output itself; a post pass reads it.
  const Image& lit() const {
    const int output = shape.litOutput();
    return output == gpu::OUTPUT_RADIANCE ? radiance : output == gpu::OUTPUT_DISPLAY ? resolved : final;
  }
  // The storage images a frame writes, moved to GENERAL; what they held is not needed.
  void recordToGeneral(const vk::raii::CommandBuffer& cmd) const;
  // The G-buffer's depth copied into forwardDepth (TRANSFER_DST, as the forward pass takes it),
  // after the lighting pass and before the forward pass.
  void recordForwardDepth(const vk::raii::CommandBuffer& cmd) const;

  FrameShape shape;
  // What the G-buffer (depth and gb targets) was last drawn from (frame_reuse.h): empty while
  // it holds nothing a frame can take, before its first frame and while one draws it.
  DrawnInputs gbufferDrawnFrom;
  Image depth;
  std::array<Image, kGbufferTargets> gbuffer;  // a layer's only where the frame has it
  // The forward pass's depth, where the frame has blended surfaces: the G-buffer's, copied, as
  // the pass writes the blended surfaces' depth and the G-buffer's stays as drawn for a re-shade.
  Image forwardDepth;
  Image radiance;  // the resolve's input: SSAA's samples, blended surfaces' destination
  Image resolved;  // FXAA's input
  Image final;
  std::array<Image, gpu::AOV_COUNT> aovImages;        // the internal size where written, else 1x1
  vk::raii::Framebuffer framebuffer{nullptr};         // the G-buffer pass's
  vk::raii::Framebuffer forwardFramebuffer{nullptr};  // the forward pass's: radiance and depth, when blended
  Buffer finalReadback;
  std::array<Buffer, gpu::AOV_COUNT> aovReadback;  // where written, else none
};

}  // namespace lucent
