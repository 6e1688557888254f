#version 450
#extension GL_GOOGLE_include_directive : require
// Resolve: SSAA box filter (4 samples a pixel) or a plain copy, exposure, tone map. Writes
// the final image, or, when FXAA follows, the premultiplied display-referred image it filters.
#include "tonemap.glsl"
#include "output.glsl"

layout(constant_id = 0) const int TONEMAP = 0;   // TONEMAP_*
layout(constant_id = 1) const bool SSAA4 = false;
layout(constant_id = 2) const bool FINAL = true;  // false: FXAA runs next

layout(local_size_x = 16, local_size_y = 16) in;
layout(set = 0, binding = 0) uniform sampler2D radiance;  // alpha: coverage (1 on the model)
layout(set = 0, binding = 1, rgba32f) uniform writeonly image2D resolved;

vec4 shadedSample(ivec2 p) {
  vec4 r = texelFetch(radiance, p, 0);
  return r.a > 0.0 ? vec4(toneMap(r.rgb * outputParams.exposureScale, TONEMAP) * r.a, r.a) : vec4(0.0);
}

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(pixel, imageSize(resolved)))) return;
  vec4 c;
  if (SSAA4) {
    ivec2 s = pixel * 2;
    c = 0.25 * (shadedSample(s) + shadedSample(s + ivec2(1, 0)) + shadedSample(s + ivec2(0, 1)) + shadedSample(s + ivec2(1, 1)));
  } else {
    c = shadedSample(pixel);
  }
  imageStore(resolved, pixel, FINAL ? overBackground(c, TONEMAP != TONEMAP_LINEAR) : c);
}
