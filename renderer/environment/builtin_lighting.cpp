#include "environment/builtin_lighting.h"

#include "core/invariant.h"
#include "environment/builtin_tables.h"

namespace lucent {

const BrdfLut& brdfLut() {
  static const BrdfLut lut = [] {
    BrdfLut t{builtin::kBrdfLutSize, {}};
    for (int i = 0; i < t.size * t.size; ++i)
      t.texels.emplace_back(builtin::kBrdfLut[3 * i], builtin::kBrdfLut[3 * i + 1], builtin::kBrdfLut[3 * i + 2], 0);
    return t;
  }();
  return lut;
}

const EnvironmentLighting& studioLighting() {
  static const EnvironmentLighting lighting = [] {
    EnvironmentLighting l;
    for (int k = 0; k < 9; ++k)
      l.irradiance.coefficients[k] = {builtin::kStudioIrradianceSh[3 * k], builtin::kStudioIrradianceSh[3 * k + 1],
                                      builtin::kStudioIrradianceSh[3 * k + 2]};
    const PrefilterSettings settings;
    size_t at = 0;
    for (int i = 0; i < settings.levels; ++i) {
      EquirectImage level = makeEquirect(std::max(2, settings.width >> i), std::max(1, (settings.width >> i) / 2));
      for (glm::vec3& t : level.texels) {
        t = {builtin::kStudioSpecular[at], builtin::kStudioSpecular[at + 1], builtin::kStudioSpecular[at + 2]};
        at += 3;
      }
      l.specular.levels.push_back(std::move(level));
    }
    LUCENT_CHECK(at == builtin::kStudioSpecularFloats, "the compiled-in studio levels match PrefilterSettings");
    return l;
  }();
  return lighting;
}

}  // namespace lucent
