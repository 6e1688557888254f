#pragma once
// RenderStats: what one frame cost, stage by stage (`lucent render -v`, the service's
// Server-Timing), and what the frame did and skipped.
#include <cstdint>

namespace lucent {

struct RenderStats {
  double uploadMs = 0, shadowMs = 0, gbufferMs = 0, lightingMs = 0, postMs = 0, readbackMs = 0, totalMs = 0;
  uint32_t tilesShaded = 0, tilesTranslucent = 0, lightTilePairs = 0, lights = 0;
  uint32_t shadowViews = 0;           // shadow maps rendered (shading.md S1): 0, no shadow pass
  uint32_t lightsLeftUnshadowed = 0;  // lights that cast but found no room (limits.md)
  bool translucencyPath = false;      // the translucency variant of the lighting pass ran
  bool gpuSceneReused = false;
  // The frame took the G-buffer or the shadow maps a frame before it drew, as it would have
  // drawn the same (renderer/gpu/frame_reuse.h): a re-shade.
  bool gbufferReused = false, shadowsReused = false;
  const char* environment = "none";  // "none", "hit" (on the device already) or "miss" (computed: environmentMs)
  double environmentMs = 0;
  uint64_t decodedTextureBytes = 0;
  // What the textures' levels hold on the device: the finest level each frame can sample and
  // those below it (renderer/gpu/finest_mip_level.h), not the levels above.
  uint64_t deviceTextureBytes = 0;
  // The G-buffer layers (bit GBUFFER_LAYER_* set) the frame's surfaces needed past its targets,
  // left out (shading.md "Anisotropy"): 0 but where a frame needs all five.
  uint32_t gbufferLayersLeftOut = 0;
};

}  // namespace lucent
