#version 450
#extension GL_GOOGLE_include_directive : require
// Shadow pass, fragment stage of a masked caster (alphaMode MASK): a texel of the map is
// covered where the surface's alpha (base colour factor x texture x vertex colour) reaches
// the cutoff, as in the G-buffer. Opaque casters have no fragment stage: depth alone.
#include "scene_data.glsl"
#include "brdf.glsl"
#include "clearcoat.glsl"
#include "sheen.glsl"
#include "iridescence.glsl"
#include "material_inputs.glsl"

void main() {
  MaterialData m = materials[draw.material];
  if (TEXTURED) uvDx = dFdx(inUv), uvDy = dFdy(inUv);
  float alpha = m.baseColorFactor.a * SAMPLE_SLOT(m, SLOT_BASE_COLOR, vec4(1.0)).a * (VERTEX_COLOR ? inColor.a : 1.0);
  if (alpha < m.alphaCutoff) discard;
}
