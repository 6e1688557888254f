// The baker against closed forms (baking.md): for falloff none, the fraction of
// cosine-weighted rays that meet the surface within D.
//   sphere of radius r: chord 2r cos(theta), so t = min(1, (D / 2r)^2);
//   slab of thickness h (a box much wider than D): chord h / cos(theta), so t = 1 - min(1, h/D)^2.
// The mean over the points must be within 0.01 of t, and their spread within two standard
// deviations of Monte Carlo, sqrt(t(1-t)/K) (for any weight in [0, 1] of mean t, at most).
#include <cmath>
#include <numeric>

#include <gtest/gtest.h>

#include "bake_cache.h"
#include "occluder_scene.h"
#include "shapes.h"
#include "thickness_baker.h"
#include "uv_layout.h"

namespace lucent::bake {
namespace {

struct Stats {
  double mean = 0, sd = 0;
  size_t count = 0;
};

template <typename Pred>
Stats stats(const std::vector<float>& values, Pred&& use) {
  Stats s;
  double sum = 0, sum2 = 0;
  for (size_t i = 0; i < values.size(); ++i) {
    if (!use(i)) continue;
    sum += values[i];
    sum2 += double(values[i]) * values[i];
    ++s.count;
  }
  s.mean = sum / s.count;
  s.sd = std::sqrt(std::max(0.0, sum2 / s.count - s.mean * s.mean));
  return s;
}

void expectClosedForm(const Stats& s, double expected, int samples, const std::string& what) {
  ASSERT_GT(s.count, 50u) << what;
  EXPECT_NEAR(s.mean, expected, 0.01) << what;
  // A small allowance on top of Monte Carlo's spread for the tessellation (chords of a
  // polygonal sphere differ from the round one by ~1e-3 of r).
  EXPECT_LE(s.sd, 2.0 * std::sqrt(expected * (1 - expected) / samples) + 0.004) << what;
}

Settings settings(Mode mode, double maxDistance, int samples = 64) {
  Settings s;
  s.mode = mode;
  s.maxDistance = maxDistance;
  s.samples = samples;
  s.resolution = 128;
  return s;
}

// Texture mode: the covered texels (before dilation); vertex mode: the material's vertices.
std::vector<float> coveredValues(const Mesh& mesh, const BakeResult& r) {
  if (r.mode == Mode::Vertex) return r.vertexValues;
  const UvLayout layout = rasterizeUvLayout(mesh, 0, r.resolution);
  std::vector<float> v;
  for (size_t i = 0; i < layout.texelPoint.size(); ++i)
    if (layout.texelPoint[i] >= 0) v.push_back(r.map[i]);
  return v;
}

struct SphereCase {
  Mode mode;
  double scale;     // radius
  double distance;  // maxDistance / radius
};

class SphereClosedForm : public ::testing::TestWithParam<SphereCase> {};

TEST_P(SphereClosedForm, MeanAndSpreadMatchMinOneDOver2rSquared) {
  const SphereCase c = GetParam();
  const Mesh mesh = test::uvSphere(c.scale);
  const OccluderScene occluders(mesh);
  const BakeResult r = bakeMaterial(mesh, occluders, 0, settings(c.mode, c.distance * c.scale));
  ASSERT_EQ(r.mode, c.mode);
  const double expected = std::min(1.0, std::pow(c.distance / 2, 2));
  const std::vector<float> v = coveredValues(mesh, r);
  expectClosedForm(stats(v, [](size_t) { return true; }), expected, 64,
                   std::string(modeName(c.mode)) + " r=" + std::to_string(c.scale) + " D/r=" + std::to_string(c.distance));
}

INSTANTIATE_TEST_SUITE_P(ScalesAndDistances, SphereClosedForm,
                         ::testing::Values(SphereCase{Mode::Texture, 1, 0.5}, SphereCase{Mode::Texture, 1, 1.0},
                                           SphereCase{Mode::Texture, 1e-3, 1.5}, SphereCase{Mode::Texture, 1e4, 1.0},
                                           SphereCase{Mode::Texture, 1e4, 2.5}, SphereCase{Mode::Vertex, 1, 0.5},
                                           SphereCase{Mode::Vertex, 1e-3, 1.0}, SphereCase{Mode::Vertex, 1e4, 1.5},
                                           SphereCase{Mode::Vertex, 1, 2.5}));

struct SlabCase {
  Mode mode;
  double scale;     // slab thickness h
  double distance;  // maxDistance / h
};

class SlabClosedForm : public ::testing::TestWithParam<SlabCase> {};

TEST_P(SlabClosedForm, MeanAndSpreadMatchOneMinusHOverDSquared) {
  const SlabCase c = GetParam();
  const double h = c.scale, D = c.distance * h;
  // 20h wide: points within 10h - D of the centre cannot reach the sides within D.
  const Mesh mesh = test::box(glm::dvec3(10 * h, h / 2, 10 * h), 48);
  const OccluderScene occluders(mesh);
  const BakeResult r = bakeMaterial(mesh, occluders, 0, settings(c.mode, D));
  const double expected = 1 - std::pow(std::min(1.0, 1.0 / c.distance), 2);
  const double reach = 10 * h - D - 0.5 * h;
  std::vector<glm::vec3> where;  // the point of each value
  std::vector<float> values;
  if (r.mode == Mode::Vertex) {
    where = mesh.positions;
    values = r.vertexValues;
  } else {
    const UvLayout layout = rasterizeUvLayout(mesh, 0, r.resolution);
    for (size_t i = 0; i < layout.texelPoint.size(); ++i) {
      if (layout.texelPoint[i] < 0) continue;
      where.push_back(layout.points[layout.texelPoint[i]].position);
      values.push_back(r.map[i]);
    }
  }
  const auto onBroadFace = [&](size_t i) {
    const glm::vec3 p = where[i];
    return std::abs(std::abs(p.y) - h / 2) < 1e-6 * h && std::abs(p.x) < reach && std::abs(p.z) < reach;
  };
  expectClosedForm(stats(values, onBroadFace), expected, 64,
                   std::string(modeName(c.mode)) + " h=" + std::to_string(h) + " D/h=" + std::to_string(c.distance));
}

INSTANTIATE_TEST_SUITE_P(ScalesAndDistances, SlabClosedForm,
                         ::testing::Values(SlabCase{Mode::Texture, 1, 1.5}, SlabCase{Mode::Texture, 1e-3, 3},
                                           SlabCase{Mode::Texture, 1e4, 0.8}, SlabCase{Mode::Vertex, 1, 3},
                                           SlabCase{Mode::Vertex, 1e4, 1.5}, SlabCase{Mode::Vertex, 1e-3, 2}));

// The transmittance law (baking.md): per channel, the mean of exp(-d / l) over the rays,
// d the chord to the far side; cosine-weighted, cos(theta) = sqrt(u) with u uniform, so
//   sphere of radius r, d = 2r cos(theta): T = (2 / a^2) (1 - e^-a (1 + a)), a = 2r / l;
//   slab of thickness h, d = h / cos(theta): T = 2 E_3(h / l), E_n the exponential integral.
double sphereTransmittance(double r, double l) {
  const double a = 2 * r / l;
  return 2 / (a * a) * (1 - std::exp(-a) * (1 + a));
}

double slabTransmittance(double h, double l) {
  const double b = h / l;
  const double e1 = -std::expint(-b);       // E_1(b)
  const double e2 = std::exp(-b) - b * e1;  // E_{n+1} = (e^-b - b E_n) / n
  const double e3 = (std::exp(-b) - b * e2) / 2;
  return 2 * e3;
}

// Channel c of a transmittance bake's values (channel after channel).
std::vector<float> channel(const std::vector<float>& values, int c) {
  const size_t n = values.size() / 3;
  return {values.begin() + c * n, values.begin() + (c + 1) * n};
}

Settings transmittance(Mode mode, glm::dvec3 meanFreePath) {
  Settings s = settings(mode, 1.0);
  s.law = Law::Transmittance;
  s.meanFreePath = meanFreePath;
  return s;
}

TEST(TransmittanceClosedForm, SphereMatchesItsChordIntegralInEachChannel) {
  for (const double r : {1e-3, 1.0}) {
    const Mesh mesh = test::uvSphere(r);
    const OccluderScene occluders(mesh);
    const glm::dvec3 l = glm::dvec3(0.3, 1.0, 3.0) * r;  // red scatters least far: a thick red, a thin blue
    for (const Mode mode : {Mode::Vertex, Mode::Texture}) {
      const BakeResult b = bakeMaterial(mesh, occluders, 0, transmittance(mode, l));
      ASSERT_EQ(b.channels, 3);
      for (int c = 0; c < 3; ++c) {
        BakeResult one = b;
        (mode == Mode::Vertex ? one.vertexValues : one.map) = channel(mode == Mode::Vertex ? b.vertexValues : b.map, c);
        expectClosedForm(stats(coveredValues(mesh, one), [](size_t) { return true; }), sphereTransmittance(r, l[c]), 64,
                         std::string(modeName(mode)) + " r=" + std::to_string(r) + " l/r=" + std::to_string(l[c] / r));
      }
    }
  }
}

TEST(TransmittanceClosedForm, SlabMatchesTwiceE3OfHOverL) {
  const double h = 1.0;
  const Mesh mesh = test::box(glm::dvec3(10 * h, h / 2, 10 * h), 48);
  const OccluderScene occluders(mesh);
  const glm::dvec3 l(0.25, 1.0, 4.0);
  const BakeResult r = bakeMaterial(mesh, occluders, 0, transmittance(Mode::Vertex, l));
  const auto onBroadFace = [&](size_t i) {
    const glm::vec3 p = mesh.positions[i];
    return std::abs(std::abs(p.y) - h / 2) < 1e-6 * h && std::abs(p.x) < 5 * h && std::abs(p.z) < 5 * h;
  };
  for (int c = 0; c < 3; ++c)
    expectClosedForm(stats(channel(r.vertexValues, c), onBroadFace), slabTransmittance(h, l[c]), 64,
                     "slab h/l=" + std::to_string(h / l[c]));
}

TEST(TransmittanceClosedForm, TheLawAndItsMeanFreePathAreInTheCacheKey) {
  Settings occlusion, thin = transmittance(Mode::Auto, glm::dvec3(0.001)), thick = transmittance(Mode::Auto, glm::dvec3(0.002));
  EXPECT_NE(cacheKey("g", 0, occlusion), cacheKey("g", 0, thin));
  EXPECT_NE(cacheKey("g", 0, thin), cacheKey("g", 0, thick));
  occlusion.meanFreePath = glm::dvec3(5);  // not read by the occlusion law: the same entry
  EXPECT_EQ(cacheKey("g", 0, occlusion), cacheKey("g", 0, Settings{}));
}

TEST(ScaleInvariance, SpheresFromMillimetresToKilometresGiveTheSameMap) {
  std::vector<std::vector<float>> maps;
  for (double r : {1e-3, 1.0, 1e4}) {
    const Mesh mesh = test::uvSphere(r, 64, 32, glm::dvec3(3 * r, -2 * r, r));  // off the origin, too
    const OccluderScene occluders(mesh);
    maps.push_back(bakeMaterial(mesh, occluders, 0, settings(Mode::Texture, 1.2 * r)).map);
  }
  for (size_t k = 1; k < maps.size(); ++k) {
    double diff = 0;
    for (size_t i = 0; i < maps[0].size(); ++i) diff += std::abs(maps[k][i] - maps[0][i]);
    EXPECT_LT(diff / maps[0].size(), 2e-3) << "scale " << k;
  }
}

TEST(LowDiscrepancy, ConvergesFasterThanIndependentRays) {
  const Mesh mesh = test::uvSphere(1.0, 64, 32);
  const OccluderScene occluders(mesh);
  const double expected = std::pow(1.2 / 2, 2);
  auto rms = [&](Sampling sampling) {
    Settings s = settings(Mode::Vertex, 1.2, 64);
    s.sampling = sampling;
    const BakeResult r = bakeMaterial(mesh, occluders, 0, s);
    double e = 0;
    for (float t : r.vertexValues) e += (t - expected) * (t - expected);
    return std::sqrt(e / r.vertexValues.size());
  };
  const double independent = rms(Sampling::Independent), sobol = rms(Sampling::LowDiscrepancy);
  EXPECT_NEAR(independent, std::sqrt(expected * (1 - expected) / 64), 0.01);  // Monte Carlo's own error
  EXPECT_LT(sobol, 0.6 * independent);
}

}  // namespace
}  // namespace lucent::bake
