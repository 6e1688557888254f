#pragma once
// What a frame takes from the frames before it instead of drawing it again: the re-shade of a
// slider move. The G-buffer holds the surfaces the camera sees and their material inputs; the
// shadow maps hold the depths the lights see. A frame whose G-buffer pass would read the same
// inputs as the kept G-buffer of its shape was drawn from runs only the lighting, forward and
// post passes; one whose shadow pass would read the same inputs as the kept maps skips it.
//
// Each key is the bytes of every input its pass reads, so that equal keys draw equal images
// (tests/renderer/frame_reuse_test.cpp holds a re-shaded frame to the same frame drawn from
// scratch, byte for byte). It starts with the GPU scene's serial, never reused, so a key cannot
// outlive the geometry and textures it was drawn from.
#include <cstdint>
#include <string>
#include <vector>

#include "gpu/gpu_types.h"

namespace lucent {

// The bytes of a pass's inputs; empty: none kept (never equal to a frame's).
using DrawnInputs = std::string;

// The G-buffer pass's: the camera and the frame's size (FrameData but for the lighting's
// ambient, lights and environment), each material but for what only the lighting and forward
// passes read (gbufferMaterial: the translucency's power, distortion, ambient and scale, its
// wrap and diffuse scale, and unlit), and which primitives are blended (the G-buffer pass
// draws the others). The layers, precision and line width are the targets' shape's and the
// device's: a key is only compared with one of the same shape on the same renderer.
DrawnInputs gbufferInputs(uint64_t gpuScene, const gpu::FrameData& frame, const std::vector<gpu::MaterialData>& materials,
                          const std::vector<bool>& blended);

// The shadow pass's: the views (shadow_views.h, as the pass reads them: each light's view and
// the maps' resolution), which primitives cast (those not blended), and each material but for
// what a caster's depth cannot depend on (casterMaterial: its colours, metallic, roughness and
// thickness; its cutoff, base colour alpha, textures and faces are kept).
DrawnInputs shadowInputs(uint64_t gpuScene, const std::vector<gpu::ShadowView>& views, const std::vector<gpu::MaterialData>& materials,
                         const std::vector<bool>& blended);

// A material as each pass reads it: what it does not read at its default. Whatever is not
// named here is read, so a field added to MaterialData is in both keys until it is named.
gpu::MaterialData gbufferMaterial(gpu::MaterialData m);
gpu::MaterialData casterMaterial(gpu::MaterialData m);

}  // namespace lucent
