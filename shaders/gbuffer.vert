#version 450
#extension GL_GOOGLE_include_directive : require
// G-buffer pass, vertex stage: a geometry's vertices placed in world space by the instance
// drawn (Model::instances: the identity for a primitive placed once, whose vertices the
// loader placed).
// Built a second time with SHADOW_CASTER defined for the shadow pass's masked casters
// (shadow_pass.h), which projects the same vertices into a light's view, given by its push
// constant (opaque casters have shadow.vert).
#include "scene_data.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inTangent;
layout(location = 3) in vec2 inUv0;
layout(location = 4) in vec2 inUv1;
layout(location = 5) in vec4 inColor;
layout(location = 6) in vec3 inThickness;
layout(location = 7) in mat4 instanceWorld;
layout(location = 11) in mat3 instanceNormalMatrix;
layout(location = 14) in float instanceHandedness;

layout(location = 0) out vec3 outPosition;
layout(location = 1) out vec3 outNormal;
layout(location = 2) out vec4 outTangent;
layout(location = 3) out vec4 outUv;
layout(location = 4) out vec4 outColor;
layout(location = 5) out vec3 outThickness;

#ifdef SHADOW_CASTER
// After the fragment stage's Draw constants (material_inputs.glsl), which a masked caster reads.
layout(push_constant) uniform ShadowCaster { layout(offset = 16) mat4 viewProjection; } caster;
#endif

void main() {
  outPosition = (instanceWorld * vec4(inPosition, 1.0)).xyz;
  outNormal = instanceNormalMatrix * inNormal;
  outTangent = vec4(mat3(instanceWorld) * inTangent.xyz, inTangent.w * instanceHandedness);
  outUv = vec4(inUv0, inUv1);
  outColor = inColor;
  outThickness = inThickness;
#ifdef SHADOW_CASTER
  gl_Position = caster.viewProjection * vec4(outPosition, 1.0);
#else
  gl_Position = frame.viewProjection * vec4(outPosition, 1.0);
#endif
  gl_PointSize = frame.pointSize;  // read only where the G-buffer pass draws points
}
