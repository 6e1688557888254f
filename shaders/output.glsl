// The last step of every image: the model (premultiplied by its coverage) over the
// background, which is never exposed or tone-mapped (scene.md "background"), then the
// sRGB transfer function for display formats. Alpha is straight, as PNG stores it.
layout(push_constant) uniform Output {
  vec4 background;   // linear RGBA
  float exposureScale; // 2^exposure
} outputParams;

vec4 overBackground(vec4 premultiplied, bool display) {
  vec4 bg = outputParams.background;
  if (display) bg.rgb = clamp(bg.rgb, 0.0, 1.0);
  float a = premultiplied.a + (1.0 - premultiplied.a) * bg.a;
  vec3 c = premultiplied.rgb + (1.0 - premultiplied.a) * bg.a * bg.rgb;
  vec3 straight = a > 0.0 ? c / a : vec3(0.0);
  return vec4(display ? srgbEncode(straight) : straight, a);
}
