#version 450
#extension GL_GOOGLE_include_directive : require
// FXAA (Lottes 2009, the "console" variant): finds the local edge direction from the
// luma of the four diagonal neighbours and blends along it with bilinear taps. A diagonal
// neighbour is the bilinear tap half a pixel away, the mean of a 2x2 block: it is summed
// from the 3x3 neighbourhood, loaded once (llvmpipe's float bilinear filter costs ~5x a load).
#include "gpu_interface.h"
#include "tonemap.glsl"
#include "output.glsl"

layout(constant_id = 0) const int TONEMAP = 0;
layout(local_size_x = WORKGROUP_SIZE, local_size_y = WORKGROUP_SIZE) in;
layout(set = 0, binding = BINDING_POST_FILTERED) uniform sampler2D resolved;  // premultiplied, bilinear
layout(set = 0, binding = BINDING_POST_OUTPUT, rgba32f) uniform writeonly image2D finalImage;
layout(set = 0, binding = BINDING_POST_INPUT, rgba32f) uniform readonly image2D resolvedTexels;  // the same image

const float EDGE_THRESHOLD = 1.0 / 8.0;
const float EDGE_THRESHOLD_MIN = 1.0 / 24.0;
const float REDUCE_MUL = 1.0 / 8.0;
const float REDUCE_MIN = 1.0 / 128.0;
const float SPAN_MAX = 8.0;

// Luma of what the viewer sees there (the background included), compressed so that HDR
// (exr) input behaves like display input.
float luma(vec4 premultiplied) {
  vec3 c = overBackground(premultiplied, false).rgb;
  c = c / (1.0 + c);
  return dot(c, vec3(0.299, 0.587, 0.114));
}

vec4 tap(vec2 uv) { return textureLod(resolved, uv, 0.0); }

// The texel at pixel + offset, clamped to the edge as the sampler is.
vec4 texel(ivec2 pixel, ivec2 offset, ivec2 size) { return imageLoad(resolvedTexels, clamp(pixel + offset, ivec2(0), size - 1)); }

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = imageSize(finalImage);
  if (any(greaterThanEqual(pixel, size))) return;
  vec2 texelSize = 1.0 / vec2(size);
  vec2 uv = (vec2(pixel) + 0.5) * texelSize;
  vec4 n[9];  // row by row, n[4] the centre
  for (int i = 0; i < 9; ++i) n[i] = texel(pixel, ivec2(i % 3 - 1, i / 3 - 1), size);
  vec4 center = n[4];
  float lNW = luma(0.25 * (n[0] + n[1] + n[3] + n[4])), lNE = luma(0.25 * (n[1] + n[2] + n[4] + n[5]));
  float lSW = luma(0.25 * (n[3] + n[4] + n[6] + n[7])), lSE = luma(0.25 * (n[4] + n[5] + n[7] + n[8]));
  float lM = luma(center);
  float lMin = min(lM, min(min(lNW, lNE), min(lSW, lSE)));
  float lMax = max(lM, max(max(lNW, lNE), max(lSW, lSE)));
  vec4 result = center;
  if (lMax - lMin >= max(EDGE_THRESHOLD_MIN, lMax * EDGE_THRESHOLD)) {
    vec2 dir = vec2(-((lNW + lNE) - (lSW + lSE)), (lNW + lSW) - (lNE + lSE));
    float reduce = max((lNW + lNE + lSW + lSE) * 0.25 * REDUCE_MUL, REDUCE_MIN);
    float scale = 1.0 / (min(abs(dir.x), abs(dir.y)) + reduce);
    dir = clamp(dir * scale, vec2(-SPAN_MAX), vec2(SPAN_MAX)) * texelSize;
    vec4 a = 0.5 * (tap(uv + dir * (1.0 / 3.0 - 0.5)) + tap(uv + dir * (2.0 / 3.0 - 0.5)));
    vec4 b = 0.5 * a + 0.25 * (tap(uv - dir * 0.5) + tap(uv + dir * 0.5));
    float lB = luma(b);
    result = (lB < lMin || lB > lMax) ? a : b;
  }
  imageStore(finalImage, pixel, outputPixel(result, TONEMAP));
}
