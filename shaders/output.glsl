// The steps from radiance to an output pixel (scene.md "output"), shared by the pass that
// ends at the output: the lighting pass itself, or the SSAA resolve, or FXAA.
// Requires tonemap.glsl.
layout(push_constant) uniform Output {
  vec4 background;   // linear RGBA
  float exposureScale; // 2^exposure
} outputParams;

// Radiance premultiplied by its coverage (alpha: 1 on the model, 0 on the background, between
// where a blended surface lets the background through) -> the model, exposed, tone-mapped
// and premultiplied by its coverage.
vec4 displayReferred(vec4 radianceCoverage, int tonemap) {
  if (radianceCoverage.a <= 0.0) return vec4(0.0);
  vec3 c = toneMap(radianceCoverage.rgb / radianceCoverage.a * outputParams.exposureScale, tonemap);
  return vec4(c * radianceCoverage.a, radianceCoverage.a);
}

// The last step of every image: the model (premultiplied by its coverage) over the
// background, which is never exposed or tone-mapped (scene.md "background"), then the
// sRGB transfer function for display formats. Alpha is straight, as PNG stores it.
vec4 overBackground(vec4 premultiplied, bool display) {
  vec4 bg = outputParams.background;
  if (display) bg.rgb = clamp(bg.rgb, 0.0, 1.0);
  float a = premultiplied.a + (1.0 - premultiplied.a) * bg.a;
  vec3 c = premultiplied.rgb + (1.0 - premultiplied.a) * bg.a * bg.rgb;
  vec3 straight = a > 0.0 ? c / a : vec3(0.0);
  return vec4(display ? srgbEncode(straight) : straight, a);
}

// The output pixel from the premultiplied display-referred colour.
vec4 outputPixel(vec4 premultiplied, int tonemap) { return overBackground(premultiplied, tonemap != TONEMAP_LINEAR); }
