#version 450
#extension GL_GOOGLE_include_directive : require
// Resolve: radiance (with coverage) to the display. With SSAA (SCALE 2) the box filter of the
// 4 samples of a pixel, each exposed and tone-mapped first (so that an edge against a bright
// light stays smooth); with blended surfaces and no SSAA (SCALE 1), one sample a pixel. It
// ends at the output pixel, or, when FXAA follows (OUTPUT_DISPLAY), at the display colour.
// Without either the lighting pass writes the output pixel itself.
#include "gpu_interface.h"
#include "tonemap.glsl"
#include "output.glsl"

layout(constant_id = 0) const int TONEMAP = 0;   // TONEMAP_*
layout(constant_id = 1) const int SCALE = 2;     // samples a side of a pixel
layout(constant_id = 2) const int OUTPUT = OUTPUT_FINAL;

layout(local_size_x = WORKGROUP_SIZE, local_size_y = WORKGROUP_SIZE) in;
layout(set = 0, binding = BINDING_POST_OUTPUT, rgba32f) uniform writeonly image2D finalImage;
layout(set = 0, binding = BINDING_POST_INPUT, rgba32f) uniform readonly image2D radiance;  // SCALE x the size; alpha: coverage

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(pixel, imageSize(finalImage)))) return;
  vec4 c = vec4(0.0);
  for (int y = 0; y < SCALE; ++y)
    for (int x = 0; x < SCALE; ++x) c += displayReferred(imageLoad(radiance, pixel * SCALE + ivec2(x, y)), TONEMAP);
  c /= float(SCALE * SCALE);
  imageStore(finalImage, pixel, OUTPUT == OUTPUT_DISPLAY ? c : outputPixel(c, TONEMAP));
}
