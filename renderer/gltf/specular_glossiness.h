#pragma once
// KHR_materials_pbrSpecularGlossiness as metallic-roughness: the conversion Khronos publishes
// with the extension (its archived README, "Converting to metallic-roughness", as the glTF
// Sample Viewer and glTF-Transform do it). With a = 0.04 the dielectric specular and
// brightness(c) = sqrt(0.299 r^2 + 0.587 g^2 + 0.114 b^2):
//   s = 1 - max(specular.rgb)
//   metallic = 0 where brightness(specular) < a, else the root in [0, 1] of
//     a m^2 + (brightness(diffuse) s / (1 - a) + brightness(specular) - 2 a) m + (a - brightness(specular)) = 0
//   baseColor = mix(diffuse s / ((1 - a) max(1 - metallic, eps)), (specular - a (1 - metallic)) / max(metallic, eps), metallic^2)
//   roughness = 1 - glossiness; alpha = diffuse alpha.
#include <glm/glm.hpp>

#include "core/cancellation.h"
#include "image/texture_decode.h"

namespace lucent {

struct SpecularGlossiness {
  glm::vec4 diffuse{1};
  glm::vec3 specular{1};
  float glossiness = 1;
};

struct MetallicRoughness {
  glm::vec4 baseColor{1};
  float metallic = 0, roughness = 0;
};

MetallicRoughness toMetallicRoughness(const SpecularGlossiness& sg);

// The conversion texel by texel, for a material with a diffuseTexture (sRGB) or a
// specularGlossinessTexture (specular sRGB, glossiness in alpha) or both, each times its
// factor in `sg`: a base colour image (sRGB, RGBA8) and a metallic-roughness image (G roughness,
// B metallic), at the size of the diffuse texture if there is one (the other read at the
// nearest texel), else of the specular-glossiness texture.
struct ConvertedTextures {
  DecodedImage baseColor, metallicRoughness;
};
// `cancel` is checked every row.
ConvertedTextures toMetallicRoughnessTextures(const DecodedImage* diffuse, const DecodedImage* specularGlossiness,
                                              const SpecularGlossiness& sg, const Cancellation& cancel = Cancellation::none());

}  // namespace lucent
