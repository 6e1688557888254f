#version 450
#extension GL_GOOGLE_include_directive : require
// G-buffer pass, fragment stage: the glTF material inputs of shading.md (material_inputs.glsl)
// of every opaque and masked surface, packed (formats at Display precision; all RGBA32F at
// Float precision, frame_targets.h):
//   gb0 RGBA16     base colour (linear), occlusion
//   gb1 RGBA16     octahedral normal, metallic, roughness
//   gb2 RGBA16F    emission, material index
//   gb3 RGBA16F    local thickness t x tint (0 where not translucent)
// and the layers a frame has only where a surface it draws needs them (GBUFFER_LAYER_*), each
// in the layer target its *_TARGET constant names (-1: the frame lacks it, and nothing is
// written; the index is clamped at 0 so that no compiler meets a negative one; an attachment
// past the frame's layers is VK_ATTACHMENT_UNUSED):
//   RGBA16         specular: the dielectric's f0, f90 (shading.md F1)
//   RGBA16         clear coat: strength, roughness, octahedral normal (C0)
//   RGBA16         sheen: colour, roughness (H0)
//   RGBA16         iridescence: the film's Fresnel at N.V, its strength (K0, K1)
//   RGBA16         anisotropy: strength, octahedral direction T (N0)
#include "scene_data.glsl"
#include "normal_encoding.glsl"
#include "brdf.glsl"
#include "clearcoat.glsl"
#include "sheen.glsl"
#include "iridescence.glsl"
#include "material_inputs.glsl"

layout(constant_id = 5) const int SPECULAR_TARGET = -1;
layout(constant_id = 6) const int CLEARCOAT_TARGET = -1;
layout(constant_id = 7) const int SHEEN_TARGET = -1;
layout(constant_id = 8) const bool POINTS = false;  // the draw is glTF points: each a disc (shading.md "Points and lines")
layout(constant_id = 9) const int IRIDESCENCE_TARGET = -1;
layout(constant_id = 10) const int ANISOTROPY_TARGET = -1;

layout(location = 0) out vec4 gb0;
layout(location = 1) out vec4 gb1;
layout(location = 2) out vec4 gb2;
layout(location = 3) out vec4 gb3;
layout(location = 4) out vec4 layerTargets[GBUFFER_LAYER_TARGETS];

vec2 encodedNormal(vec3 N) { return dot(N, N) > 0.0 ? encodeNormal(N) : vec2(0.5, 0.5); }

void main() {
  MaterialData m = materials[draw.material];
  Surface s = materialSurface(m);
  if (POINTS && dot(gl_PointCoord * 2.0 - 1.0, gl_PointCoord * 2.0 - 1.0) > 1.0) discard;
  if (m.alphaCutoff >= 0.0 && s.baseColor.a < m.alphaCutoff) discard;
  gb0 = vec4(clamp(s.baseColor.rgb, 0.0, 1.0), s.occlusion);
  gb1 = vec4(encodedNormal(s.N), s.metallic, s.roughness);
  gb2 = vec4(min(s.emission, vec3(65504.0)), float(draw.material));
  gb3 = vec4(m.thicknessMode == THICKNESS_NONE ? vec3(0.0) : min(localThickness(m), vec3(65504.0)), 0.0);
  if (SPECULAR_TARGET >= 0) layerTargets[max(SPECULAR_TARGET, 0)] = s.dielectric;
  if (CLEARCOAT_TARGET >= 0) layerTargets[max(CLEARCOAT_TARGET, 0)] = vec4(s.coat.strength, s.coat.roughness, encodedNormal(s.coat.N));
  if (SHEEN_TARGET >= 0) layerTargets[max(SHEEN_TARGET, 0)] = vec4(s.sheen.color, s.sheen.roughness);
  if (IRIDESCENCE_TARGET >= 0) layerTargets[max(IRIDESCENCE_TARGET, 0)] = s.iridescence;
  if (ANISOTROPY_TARGET >= 0) layerTargets[max(ANISOTROPY_TARGET, 0)] = vec4(s.anisotropy.strength, encodedNormal(s.anisotropy.T), 0.0);
}
