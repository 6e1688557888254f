#pragma once
// ShadowPass: renders the frame's shadow maps (shading.md S1), one depth-only render a view
// (shadow_views.h), of every surface the G-buffer draws: opaque ones through the vertex stage
// alone (shadow.vert, positions only), masked ones through gbuffer.vert built with
// SHADOW_CASTER and shadow.frag, which cuts them as the G-buffer does. A double-sided
// surface casts with both faces, a single-sided one with its front (castingFaces), with a
// slope-scaled depth bias against acne; the lighting and forward passes gather the maps and
// compare their depths (shadows.glsl).
#include <map>
#include <memory>
#include <vector>

#include <vulkan/vulkan_raii.hpp>

#include "gpu/frame_reuse.h"
#include "gpu/gbuffer_pass.h"
#include "gpu/gpu_scene.h"
#include "gpu/gpu_types.h"
#include "gpu/shadow_views.h"
#include "gpu/vulkan_context.h"

namespace lucent {

// The depth maps of a frame: one layer a view, each `resolution` texels square.
struct ShadowMaps {
  ShadowMaps(const VulkanContext& vulkan, const vk::raii::RenderPass& pass, uint32_t resolution, uint32_t layers);

  uint32_t resolution, layers;
  DrawnInputs drawnFrom;  // what the maps were last drawn from (frame_reuse.h); empty: nothing
  Image depth;            // a 2D array, its view over every layer
  std::vector<vk::raii::ImageView> layerViews;
  std::vector<vk::raii::Framebuffer> framebuffers;
};

class ShadowPass {
 public:
  // The G-buffer pass's set layouts: a masked caster binds its sets.
  ShadowPass(const VulkanContext& vulkan, const GbufferPass& gbuffer);

  // Maps for `views` layers at `resolution`, kept for the next frame of the same size.
  ShadowMaps& maps(uint32_t resolution, uint32_t views);
  // Frees the maps (a large frame's do not stay).
  void release() { maps_.reset(); }

  // What the passes that read shadows bind: the maps with their sampler, or, in
  // a frame without shadows, a 1x1 placeholder the shaders never read.
  vk::DescriptorImageInfo mapsInfo(const ShadowMaps* maps) const;

  // One render a view; the G-buffer's sets give the masked casters their material.
  void record(const vk::raii::CommandBuffer& cmd, const ShadowMaps& maps, const std::vector<ShadowView>& views, const GpuScene& gpu,
              const std::vector<gpu::MaterialData>& materials, const GbufferPass::Sets& sets, const std::vector<bool>& blended);

 private:
  // What a caster's draw needs: an opaque one depth alone, a masked one shadow.frag reading
  // its base colour's alpha (material_inputs.glsl's TEXTURED and VERTEX_COLOR).
  struct Variant {
    bool masked, textured, vertexColor;
    auto operator<=>(const Variant&) const = default;
  };
  static Variant variantOf(const Primitive& p, const gpu::MaterialData& m);
  const vk::raii::Pipeline& pipeline(const Variant& variant);

  const VulkanContext& vulkan_;
  vk::raii::PipelineLayout layout_{nullptr};
  vk::raii::RenderPass renderPass_{nullptr};
  vk::raii::ShaderModule opaqueVertexShader_{nullptr}, maskedVertexShader_{nullptr}, fragmentShader_{nullptr};
  vk::raii::Sampler sampler_{nullptr};
  std::map<Variant, vk::raii::Pipeline> pipelines_;
  std::unique_ptr<ShadowMaps> placeholder_, maps_;
};

}  // namespace lucent
