#version 450
// Shadow pass, vertex stage of an opaque caster: the position alone, placed by its instance,
// into the light's view (its push constant), so that llvmpipe fetches and sets up nothing else.
// A masked caster, whose alpha needs the UVs and colours, goes through gbuffer.vert built with
// SHADOW_CASTER.
layout(location = 0) in vec3 inPosition;
layout(location = 7) in mat4 instanceWorld;  // as in gbuffer.vert

// After the fragment stage's Draw constants (material_inputs.glsl), as in gbuffer.vert.
layout(push_constant) uniform ShadowCaster { layout(offset = 16) mat4 viewProjection; } caster;

void main() { gl_Position = caster.viewProjection * (instanceWorld * vec4(inPosition, 1.0)); }
