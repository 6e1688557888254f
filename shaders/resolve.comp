#version 450
#extension GL_GOOGLE_include_directive : require
// SSAA resolve: the box filter of 4 samples a pixel, each exposed and tone-mapped first (so
// that an edge against a bright light stays smooth), to the output pixel (SSAA and FXAA
// exclude each other). Without SSAA the lighting pass writes the output pixel itself.
#include "gpu_interface.h"
#include "tonemap.glsl"
#include "output.glsl"

layout(constant_id = 0) const int TONEMAP = 0;   // TONEMAP_*

layout(local_size_x = WORKGROUP_SIZE, local_size_y = WORKGROUP_SIZE) in;
layout(set = 0, binding = BINDING_POST_OUTPUT, rgba32f) uniform writeonly image2D finalImage;
layout(set = 0, binding = BINDING_POST_INPUT, rgba32f) uniform readonly image2D radiance;  // 2x the size; alpha: coverage

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(pixel, imageSize(finalImage)))) return;
  ivec2 s = pixel * 2;
  vec4 c = 0.25 * (displayReferred(imageLoad(radiance, s), TONEMAP) + displayReferred(imageLoad(radiance, s + ivec2(1, 0)), TONEMAP) +
                   displayReferred(imageLoad(radiance, s + ivec2(0, 1)), TONEMAP) + displayReferred(imageLoad(radiance, s + ivec2(1, 1)), TONEMAP));
  imageStore(finalImage, pixel, outputPixel(c, TONEMAP));
}
