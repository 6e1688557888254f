#include "gltf/specular_glossiness.h"

#include <algorithm>
#include <cmath>

#include "image/srgb.h"

namespace lucent {
namespace {

constexpr float kDielectricSpecular = 0.04f;
constexpr float kEpsilon = 1e-6f;

float brightness(const glm::vec3& c) { return std::sqrt(0.299f * c.r * c.r + 0.587f * c.g * c.g + 0.114f * c.b * c.b); }

float solveMetallic(float diffuse, float specular, float oneMinusSpecularStrength) {
  if (specular < kDielectricSpecular) return 0;
  const float a = kDielectricSpecular;
  const float b = diffuse * oneMinusSpecularStrength / (1 - a) + specular - 2 * a;
  const float c = a - specular;
  const float discriminant = std::max(0.0f, b * b - 4 * a * c);
  return std::clamp((-b + std::sqrt(discriminant)) / (2 * a), 0.0f, 1.0f);
}

uint8_t unorm(float c) { return static_cast<uint8_t>(std::lround(std::clamp(c, 0.0f, 1.0f) * 255)); }
float srgbToLinear(uint8_t code) { return srgbDecode(code / 255.0f); }
uint8_t linearToSrgb(float c) { return unorm(srgbEncode(std::clamp(c, 0.0f, 1.0f))); }

// The texel of `image` nearest to (x, y) of a width x height image.
const uint8_t* nearestTexel(const DecodedImage& image, int x, int y, int width, int height) {
  const int tx = std::min(image.width - 1, int((x + 0.5) * image.width / width));
  const int ty = std::min(image.height - 1, int((y + 0.5) * image.height / height));
  return &image.rgba[(size_t(ty) * image.width + tx) * 4];
}

}  // namespace

ConvertedTextures toMetallicRoughnessTextures(const DecodedImage* diffuse, const DecodedImage* specularGlossiness,
                                              const SpecularGlossiness& sg, const Cancellation& cancel) {
  const DecodedImage& size = diffuse ? *diffuse : *specularGlossiness;
  ConvertedTextures out{{size.width, size.height, {}}, {size.width, size.height, {}}};
  out.baseColor.rgba.resize(size_t(size.width) * size.height * 4);
  out.metallicRoughness.rgba.resize(out.baseColor.rgba.size());
  for (int y = 0; y < size.height; ++y) {
    cancel.check();
    for (int x = 0; x < size.width; ++x) {
      SpecularGlossiness texel = sg;
      if (diffuse) {
        const uint8_t* d = nearestTexel(*diffuse, x, y, size.width, size.height);
        texel.diffuse *= glm::vec4(srgbToLinear(d[0]), srgbToLinear(d[1]), srgbToLinear(d[2]), d[3] / 255.0f);
      }
      if (specularGlossiness) {
        const uint8_t* s = nearestTexel(*specularGlossiness, x, y, size.width, size.height);
        texel.specular *= glm::vec3(srgbToLinear(s[0]), srgbToLinear(s[1]), srgbToLinear(s[2]));
        texel.glossiness *= s[3] / 255.0f;
      }
      const MetallicRoughness mr = toMetallicRoughness(texel);
      uint8_t* base = &out.baseColor.rgba[(size_t(y) * size.width + x) * 4];
      uint8_t* orm = &out.metallicRoughness.rgba[(size_t(y) * size.width + x) * 4];
      base[0] = linearToSrgb(mr.baseColor.r), base[1] = linearToSrgb(mr.baseColor.g), base[2] = linearToSrgb(mr.baseColor.b);
      base[3] = unorm(mr.baseColor.a);
      orm[0] = 255, orm[1] = unorm(mr.roughness), orm[2] = unorm(mr.metallic), orm[3] = 255;
    }
  }
  return out;
}

MetallicRoughness toMetallicRoughness(const SpecularGlossiness& sg) {
  const glm::vec3 diffuse(sg.diffuse);
  const float oneMinusSpecularStrength = 1 - std::max({sg.specular.r, sg.specular.g, sg.specular.b});
  const float metallic = solveMetallic(brightness(diffuse), brightness(sg.specular), oneMinusSpecularStrength);
  const glm::vec3 fromDiffuse = diffuse * (oneMinusSpecularStrength / (1 - kDielectricSpecular) / std::max(1 - metallic, kEpsilon));
  const glm::vec3 fromSpecular = (sg.specular - kDielectricSpecular * (1 - metallic)) / std::max(metallic, kEpsilon);
  const glm::vec3 base = glm::clamp(glm::mix(fromDiffuse, fromSpecular, metallic * metallic), 0.0f, 1.0f);
  return {glm::vec4(base, sg.diffuse.a), metallic, std::clamp(1 - sg.glossiness, 0.0f, 1.0f)};
}

}  // namespace lucent
