#include "environment/specular_prefilter.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <tbb/parallel_for.h>

#include "environment/ggx_sampling.h"

namespace lucent {
namespace {

// The samples of one level's lobe, the same for every texel: L about +Z (N = V = R), its
// N.L, and the chain level whose texels are as large as the solid angle 1 / (samples pdf) the
// sample stands for.
struct LobeSample {
  glm::dvec3 L;
  double NdotL, lod;
};

std::vector<LobeSample> lobeSamples(double alpha, int samples, const EquirectImage& source) {
  const double texelAngle = 4 * std::numbers::pi / (double(source.width) * source.height);
  std::vector<LobeSample> lobe;
  for (int i = 0; i < samples; ++i) {
    const glm::dvec3 H = sampleGgxHalfVector(hammersley(i, samples), alpha);
    const double NdotL = 2 * H.z * H.z - 1;  // L = reflect(-N, H)
    if (NdotL <= 0) continue;
    const double pdf = ggxDistribution(H.z, alpha) / 4;  // D N.H / (4 V.H), V.H = N.H
    lobe.push_back({2 * H.z * H - glm::dvec3(0, 0, 1), NdotL, std::max(0.0, 0.5 * std::log2(1 / (samples * pdf * texelAngle)) + 1)});
  }
  return lobe;
}

glm::vec3 prefilteredTexel(const std::vector<EquirectImage>& chain, const glm::dvec3& R, const std::vector<LobeSample>& lobe) {
  const glm::dmat3 frame = frameAround(R);
  glm::dvec3 sum(0);
  double weight = 0;
  for (const LobeSample& s : lobe) {
    sum += glm::dvec3(sampleChain(chain, frame * s.L, s.lod)) * s.NdotL;
    weight += s.NdotL;
  }
  return glm::vec3(sum / weight);
}

EquirectImage prefilteredLevel(const std::vector<EquirectImage>& chain, int width, double roughness, int samples) {
  EquirectImage level = makeEquirect(width, std::max(1, width / 2));
  const std::vector<LobeSample> lobe = lobeSamples(roughness * roughness, samples, chain[0]);
  // Level 0, a mirror: the source at this level's resolution.
  const double mirrorLod = std::max(0.0, std::log2(double(chain[0].width) / width));
  tbb::parallel_for(0, level.height, [&](int y) {
    for (int x = 0; x < level.width; ++x) {
      const glm::dvec3 R = texelDirection(level, x, y);
      level.at(x, y) = roughness == 0 ? sampleChain(chain, R, mirrorLod) : prefilteredTexel(chain, R, lobe);
    }
  });
  return level;
}

}  // namespace

std::vector<EquirectImage> boxChain(const EquirectImage& image) {
  std::vector<EquirectImage> chain{image};
  while (chain.back().width > 4 && chain.back().height > 2) chain.push_back(halved(chain.back()));
  return chain;
}

glm::vec3 sampleChain(const std::vector<EquirectImage>& chain, const glm::dvec3& direction, double lod) {
  const glm::dvec2 uv = equirectCoordinates(direction);
  const double clamped = std::clamp(lod, 0.0, double(chain.size() - 1));
  const int lower = int(std::floor(clamped)), upper = std::min(lower + 1, int(chain.size()) - 1);
  return glm::mix(sampleBilinear(chain[lower], uv), sampleBilinear(chain[upper], uv), float(clamped - lower));
}

PrefilteredSpecular prefilterSpecular(const EquirectImage& radiance, const PrefilterSettings& s) {
  const std::vector<EquirectImage> chain = boxChain(radiance);
  PrefilteredSpecular out;
  for (int i = 0; i < s.levels; ++i)
    out.levels.push_back(prefilteredLevel(chain, std::max(2, s.width >> i), double(i) / (s.levels - 1), s.samples << std::max(0, i - 1)));
  return out;
}

}  // namespace lucent
