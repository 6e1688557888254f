#version 450
#extension GL_GOOGLE_include_directive : require
// G-buffer pass, fragment stage: the glTF material inputs of shading.md (material_inputs.glsl)
// of every opaque and masked surface, packed (formats at Display precision; all RGBA32F at
// Float precision, frame_targets.h):
//   gb0 RGBA16     base colour (linear), occlusion
//   gb1 RGBA16     octahedral normal, metallic, roughness
//   gb2 RGBA16F    emission, material index
//   gb3 RGBA16F    local thickness t x tint (0 where not translucent)
// and, built with SPECULAR_LAYER for a frame with a material whose dielectric is not glTF's
// core one (KHR_materials_ior, KHR_materials_specular; renderer/gpu/frame_targets.h):
//   gb4 RGBA16     the dielectric's f0, f90 (shading.md F1)
#include "scene_data.glsl"
#include "normal_encoding.glsl"
#include "material_inputs.glsl"

layout(location = 0) out vec4 gb0;
layout(location = 1) out vec4 gb1;
layout(location = 2) out vec4 gb2;
layout(location = 3) out vec4 gb3;
#ifdef SPECULAR_LAYER
layout(location = 4) out vec4 gb4;
#endif

void main() {
  MaterialData m = materials[draw.material];
  Surface s = materialSurface(m);
  if (m.alphaCutoff >= 0.0 && s.baseColor.a < m.alphaCutoff) discard;
  gb0 = vec4(clamp(s.baseColor.rgb, 0.0, 1.0), s.occlusion);
  gb1 = vec4(dot(s.N, s.N) > 0.0 ? encodeNormal(s.N) : vec2(0.5, 0.5), s.metallic, s.roughness);
  gb2 = vec4(min(s.emission, vec3(65504.0)), float(draw.material));
  gb3 = vec4(m.thicknessMode == THICKNESS_NONE ? vec3(0.0) : min(localThickness(m), vec3(65504.0)), 0.0);
#ifdef SPECULAR_LAYER
  gb4 = s.dielectric;
#endif
}
