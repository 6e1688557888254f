// Image-based lighting against closed forms (issue 12; shading.md I1-I3). On the CPU: under a
// uniform environment the SH irradiance and every prefiltered level are that radiance; the
// compiled-in BRDF table is the directional albedo of (D1)-(D6), integrated here another way;
// the prefilter is the GGX-weighted integral of a smooth environment. On the GPU: the diffuse
// term of a sphere under a uniform environment is exactly c_diff x L everywhere, and a white
// metal sphere in a white furnace reflects the directional albedo; a file that is not an
// environment is refused, naming it.
#include <chrono>
#include <cmath>
#include <map>
#include <numbers>

#include <gtest/gtest.h>
#include <stb/stb_image_write.h>

#include "core/error.h"
#include "environment/builtin_lighting.h"
#include "environment/environment_file.h"
#include "environment/ggx_sampling.h"
#include "environment/irradiance_sh.h"
#include "environment/sheen_lobe.h"
#include "environment/specular_prefilter.h"
#include "environment/studio_environment.h"
#include "gpu_test.h"
#include "model/procedural_mesh.h"

namespace lucent::test {
namespace {

EquirectImage uniformEnvironment(int width, glm::vec3 radiance) {
  EquirectImage e = makeEquirect(width, width / 2);
  for (glm::vec3& t : e.texels) t = radiance;
  return e;
}

// A midpoint rule over the hemisphere about +Z, n x 2n cells in (theta, phi): `visit(L,
// dOmega)` at each cell's centre with its solid angle.
template <class Visit>
void overHemisphere(int n, Visit visit) {
  for (int i = 0; i < n; ++i) {
    const double theta = (i + 0.5) / n * std::numbers::pi / 2;
    for (int j = 0; j < 2 * n; ++j) {
      const double phi = (j + 0.5) / (2 * n) * 2 * std::numbers::pi;
      visit(glm::dvec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)),
            std::sin(theta) * (std::numbers::pi / 2 / n) * (std::numbers::pi / n));
    }
  }
}

// The directional albedo of the specular BRDF with F = f0 (1 - Fc) + Fc, f0 = 0 or 1, by a
// midpoint rule over the hemisphere of L: independent of the table's sampling.
glm::dvec2 albedoByQuadrature(double NdotV, double roughness, int n) {
  const double alpha = roughness * roughness, a2 = alpha * alpha;
  const glm::dvec3 V(std::sqrt(1 - NdotV * NdotV), 0, NdotV);
  glm::dvec2 sum(0);
  overHemisphere(n, [&](const glm::dvec3& L, double dOmega) {
    const glm::dvec3 H = glm::normalize(L + V);
    const double NdotL = L.z, VdotH = glm::dot(V, H);
    const double vis = 0.5 / (NdotL * std::sqrt(NdotV * NdotV * (1 - a2) + a2) + NdotV * std::sqrt(NdotL * NdotL * (1 - a2) + a2));
    const double f = ggxDistribution(H.z, alpha) * vis * NdotL * dOmega;
    const double fc = std::pow(1 - VdotH, 5);
    sum += f * glm::dvec2(1 - fc, fc);
  });
  return sum;
}

TEST(EnvironmentClosedForm, UnderAUniformEnvironmentTheIrradianceAndEveryPrefilteredLevelAreItsRadiance) {
  const glm::vec3 L(0.25f, 1.0f, 3.0f);
  const EquirectImage e = uniformEnvironment(64, L);
  const IrradianceSh sh = projectIrradiance(e);
  for (const glm::dvec3& n : {glm::dvec3(0, 1, 0), glm::dvec3(0, -1, 0), glm::normalize(glm::dvec3(1, 2, -3)), glm::dvec3(1, 0, 0)}) {
    const glm::dvec3 got = reflectedIrradiance(sh, n);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c] / L[c], 1.0, 1e-4) << "E(n)/pi at n = " << n.x << "," << n.y << "," << n.z;
  }
  const PrefilteredSpecular p = prefilterSpecular(e, {32, 6, 16});
  ASSERT_EQ(p.levels.size(), 6u);
  for (const EquirectImage& level : p.levels)
    for (const glm::vec3& t : level.texels)
      for (int c = 0; c < 3; ++c) ASSERT_NEAR(t[c] / L[c], 1.0, 1e-5);
}

TEST(EnvironmentClosedForm, TheBrdfTableIsTheDirectionalAlbedoOfTheSpecularBrdf) {
  const BrdfLut& lut = brdfLut();
  ASSERT_EQ(lut.size, 32);
  double worst = 0;
  // Roughness below 0.3 is a spike the quadrature cannot resolve; NdotV from 0.1 up.
  for (int y = 10; y < 32; y += 3)
    for (int x = 3; x < 32; x += 4) {
      const glm::dvec2 expected = albedoByQuadrature((x + 0.5) / 32, (y + 0.5) / 32, 400);
      const glm::vec4 got = lut.texels[size_t(y) * 32 + x];
      worst = std::max({worst, std::abs(got.x - expected.x), std::abs(got.y - expected.y)});
      EXPECT_NEAR(got.x, expected.x, 5e-3) << "A at NdotV " << (x + 0.5) / 32 << ", roughness " << (y + 0.5) / 32;
      EXPECT_NEAR(got.y, expected.y, 5e-3) << "B at NdotV " << (x + 0.5) / 32 << ", roughness " << (y + 0.5) / 32;
    }
  std::printf("BRDF table against the quadrature: largest difference %.2e\n", worst);
}

// (H1) The Charlie distribution is normalised: integral of D_s(theta) cos(theta) over the
// hemisphere is (2 + 1/alpha) / (2 + 1/alpha) = 1 at every roughness.
TEST(EnvironmentClosedForm, TheSheenDistributionIntegratesToOne) {
  for (double roughness : {0.05, 0.3, 0.7, 1.0}) {
    const double alpha = sheenAlpha(roughness);
    const int n = 20000;
    double sum = 0;
    for (int i = 0; i < n; ++i) {
      const double theta = (i + 0.5) / n * std::numbers::pi / 2;
      sum += charlieDistribution(std::cos(theta), alpha) * std::cos(theta) * std::sin(theta) * 2 * std::numbers::pi *
             (std::numbers::pi / 2 / n);
    }
    EXPECT_NEAR(sum, 1.0, 1e-4) << "sheen roughness " << roughness;
  }
}

// (H4) The table's third channel is the sheen lobe's directional albedo, here by a midpoint
// rule over the hemisphere of L with H1 and H2 written again from shading.md: independent of
// the table's Charlie-distributed samples and of sheen_lobe.h.
double charlieByShadingMd(double NdotH, double alpha) {
  return (2 + 1 / alpha) * std::pow(1 - NdotH * NdotH, 1 / (2 * alpha)) / (2 * std::numbers::pi);
}
double sheenVisibilityByShadingMd(double NdotL, double NdotV, double alpha) {
  const double t = (1 - alpha) * (1 - alpha);
  auto l = [&](double x) {
    const double a = 21.5473 + t * (25.3245 - 21.5473), b = 3.82987 + t * (3.32435 - 3.82987), c = 0.19823 + t * (0.16801 - 0.19823);
    const double d = -1.97760 + t * (-1.27393 + 1.97760), e = -4.32054 + t * (-4.85967 + 4.32054);
    return a / (1 + b * std::pow(x, c)) + d * x + e;
  };
  auto lambda = [&](double cosine) { return cosine < 0.5 ? std::exp(l(cosine)) : std::exp(2 * l(0.5) - l(1 - cosine)); };
  const double denominator = (1 + lambda(NdotV) + lambda(NdotL)) * 4 * NdotV * NdotL;
  return denominator > 0 ? std::clamp(1 / denominator, 0.0, 1.0) : 0;
}

TEST(EnvironmentClosedForm, TheBrdfTableHoldsTheSheensDirectionalAlbedo) {
  const BrdfLut& lut = brdfLut();
  double worst = 0;
  // Below 0.3 the lobe is a spike at grazing that the quadrature cannot resolve.
  for (int y = 10; y < 32; y += 3)
    for (int x = 3; x < 32; x += 4) {
      const double NdotV = (x + 0.5) / 32, alpha = std::pow(std::max((y + 0.5) / 32, 1e-3), 2);
      const glm::dvec3 V(std::sqrt(1 - NdotV * NdotV), 0, NdotV);
      double expected = 0;
      overHemisphere(400, [&](const glm::dvec3& L, double dOmega) {
        const glm::dvec3 H = glm::normalize(L + V);
        expected += charlieByShadingMd(H.z, alpha) * sheenVisibilityByShadingMd(L.z, NdotV, alpha) * L.z * dOmega;
      });
      const double got = lut.texels[size_t(y) * 32 + x].z;
      worst = std::max(worst, std::abs(got - expected));
      EXPECT_NEAR(got, expected, 5e-3) << "E_s at NdotV " << NdotV << ", sheen roughness " << (y + 0.5) / 32;
    }
  std::printf("Sheen albedo against the quadrature: largest difference %.2e\n", worst);
}

// L(w) = 1 + 0.5 w.y + 0.3 w.x: smooth, so the prefilter's estimate must be its GGX integral.
glm::dvec3 smoothRadiance(const glm::dvec3& w) { return glm::dvec3(1 + 0.5 * w.y + 0.3 * w.x); }

glm::dvec3 prefilteredByQuadrature(const glm::dvec3& R, double roughness) {
  const double alpha = roughness * roughness;
  const glm::dmat3 frame = frameAround(R);
  const int n = 400;
  glm::dvec3 sum(0);
  double weight = 0;
  overHemisphere(n, [&](const glm::dvec3& l, double dOmega) {
    const double w = ggxDistribution(glm::normalize(l + glm::dvec3(0, 0, 1)).z, alpha) * l.z * dOmega;
    sum += w * smoothRadiance(frame * l);
    weight += w;
  });
  return sum / weight;
}

TEST(EnvironmentClosedForm, ThePrefilterIsTheGgxIntegralOfASmoothEnvironment) {
  EquirectImage e = makeEquirect(256, 128);
  for (int y = 0; y < e.height; ++y)
    for (int x = 0; x < e.width; ++x) e.at(x, y) = glm::vec3(smoothRadiance(texelDirection(e, x, y)));
  const PrefilteredSpecular p = prefilterSpecular(e);
  for (int level : {2, 3, 5}) {
    const EquirectImage& l = p.levels[level];
    const double roughness = level / 5.0;
    for (const glm::ivec2 at : {glm::ivec2(0, 0), glm::ivec2(l.width / 3, l.height / 4), glm::ivec2(l.width / 2, l.height / 2)}) {
      const glm::dvec3 expected = prefilteredByQuadrature(texelDirection(l, at.x, at.y), roughness);
      EXPECT_NEAR(l.at(at.x, at.y).r / expected.r, 1.0, 1e-2) << "level " << level << " texel " << at.x << "," << at.y;
    }
  }
}

TEST(EnvironmentFile, AFileThatIsNotAnEnvironmentIsRefusedNamingIt) {
  const std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  try {
    decodeEnvironmentFile(png, "sky.png");
    FAIL() << "a PNG is not an environment";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sky.png"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(".hdr"), std::string::npos) << e.what();
  }
  const std::vector<uint8_t> truncated = {'#', '?', 'R', 'A', 'D'};
  EXPECT_THROW(decodeEnvironmentFile(truncated, "cut.hdr"), InputError);
}

// The second probe (issue 24): a run-length scanline cut short. stb_image's RLE loop read a count
// of 0 at the end of the data for ever, holding the renderer; every cut of it is an error now.
std::vector<uint8_t> truncatedRleHdr(size_t keep) {
  const std::string header = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 4 +X 64\n";
  std::vector<uint8_t> bytes(header.begin(), header.end());
  for (uint8_t b : {2, 2, 0, 64, 0x80 + 10, 7}) bytes.push_back(b);  // an RLE scanline of 64 pixels: a run of 10, then nothing
  bytes.resize(std::min(bytes.size(), keep));
  return bytes;
}

TEST(EnvironmentFile, ATruncatedRunLengthHdrIsRefusedAtOnce) {
  for (size_t keep = 40; keep <= truncatedRleHdr(SIZE_MAX).size(); ++keep) {
    const auto start = std::chrono::steady_clock::now();
    EXPECT_THROW(decodeEnvironmentFile(truncatedRleHdr(keep), "cut.hdr"), InputError) << keep << " bytes";
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1)) << keep << " bytes";
  }
}

// A Radiance .hdr of `width` x `height` texels of one radiance.
std::vector<uint8_t> uniformHdr(int width, int height, float radiance) {
  std::vector<uint8_t> bytes;
  const std::vector<float> rgb(size_t(width) * height * 3, radiance);
  stbi_write_hdr_to_func(
      [](void* context, void* data, int size) {
        auto* out = static_cast<std::vector<uint8_t>*>(context);
        out->insert(out->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
      },
      &bytes, width, height, 3, rgb.data());
  return bytes;
}

TEST(EnvironmentFile, ACancelledDecodeStops) {
  const std::vector<uint8_t> hdr = uniformHdr(1024, 512, 1.0f);
  Cancellation cancel;
  cancel.cancel();
  EXPECT_THROW(decodeEnvironmentFile(hdr, "sky.hdr", cancel), Cancelled);
  EXPECT_EQ(decodeEnvironmentFile(hdr, "sky.hdr").width, 1024);
}

// A Radiance .hdr of one radiance everywhere, in memory, as the scene's "sky.hdr".
class UniformSky : public FileResolver {
 public:
  explicit UniformSky(float radiance) : bytes_(uniformHdr(32, 16, radiance)) {}
  std::vector<uint8_t> read(const std::string& uri) const override {
    if (uri != "sky.hdr") throw InputError(uri, "not in this test");
    return bytes_;
  }

 private:
  std::vector<uint8_t> bytes_;
};

std::string furnaceScene(const std::string& material) {
  return R"({"model": {"uri": "m"}, "camera": {"position": [0, 0, 4], "target": [0, 0, 0], "yfov": 40}, "lights": [],
    "ambient": {"intensity": 0}, "environment": {"uri": "sky.hdr"},
    "materials": [{"match": "*", )" +
         material + R"(}],
    "output": {"width": 64, "height": 64, "format": "exr", "antialias": "none", "aovs": ["albedo", "normal", "position"]}})";
}

TEST_F(GpuTest, UnderAUniformEnvironmentTheDiffuseTermOfASphereIsItsDiffuseColourTimesTheRadiance) {
  const UniformSky sky(0.5f);
  auto sphere = sphereModel({0, 0, 0}, 1.0, 48);
  // The same dielectric (f0 = 0.04) twice, black and coloured: the difference is the diffuse term alone.
  const RenderedFrame black =
      render(sphere, furnaceScene(R"("baseColorFactor": [0, 0, 0, 1], "metallicFactor": 0, "roughnessFactor": 0.6)"), nullptr, &sky);
  const RenderedFrame coloured =
      render(sphere, furnaceScene(R"("baseColorFactor": [0.8, 0.5, 0.2, 1], "metallicFactor": 0, "roughnessFactor": 0.6)"), nullptr, &sky);
  // c_diff as the G-buffer holds it: 8 bits a channel (0.5 is stored as 128/255; issue 13).
  const std::vector<float>& albedo = layer(coloured, Aov::Albedo);
  size_t covered = 0;
  double worst = 0;
  for (size_t p = 0; p < size_t(64 * 64); ++p) {
    if (coloured.rgba[p * 4 + 3] != 1.0f) continue;
    ++covered;
    for (int c = 0; c < 3; ++c) {
      const double diffuse = coloured.rgba[p * 4 + c] - black.rgba[p * 4 + c];
      worst = std::max(worst, std::abs(diffuse / (albedo[p * 4 + c] * 0.5) - 1));
    }
  }
  EXPECT_GT(covered, 1000u);
  EXPECT_LT(worst, 1e-4) << "c_diff x L everywhere on the sphere";
}

TEST_F(GpuTest, AWhiteMetalSphereInAWhiteFurnaceReflectsTheDirectionalAlbedo) {
  const UniformSky sky(1.0f);
  auto sphere = sphereModel({0, 0, 0}, 1.0, 48);
  for (double roughness : {0.4, 0.7, 1.0}) {
    const RenderedFrame img = render(
        sphere, furnaceScene(R"("baseColorFactor": [1, 1, 1, 1], "metallicFactor": 1, "roughnessFactor": )" + std::to_string(roughness)),
        nullptr, &sky);
    const auto &normal = layer(img, Aov::Normal), &position = layer(img, Aov::Position);
    double worst = 0;
    std::map<int, glm::dvec2> albedoAt;  // by NdotV in hundredths: the quadrature is slow
    for (size_t p = 0; p < size_t(64 * 64); p += 7) {
      if (img.rgba[p * 4 + 3] != 1.0f) continue;
      const glm::dvec3 N(normal[p * 4], normal[p * 4 + 1], normal[p * 4 + 2]);
      const glm::dvec3 P(position[p * 4], position[p * 4 + 1], position[p * 4 + 2]);
      const double NdotV = glm::dot(glm::normalize(N), glm::normalize(glm::dvec3(0, 0, 4) - P));
      if (NdotV < 0.1) continue;  // the rim, where the table's first texel stands for everything below it
      const int key = int(std::lround(NdotV * 100));
      if (!albedoAt.count(key)) albedoAt[key] = albedoByQuadrature(key / 100.0, roughness, 150);
      const glm::dvec2 ab = albedoAt[key];
      worst = std::max(worst, std::abs(img.rgba[p * 4] - (ab.x + ab.y)));
    }
    EXPECT_LT(worst, 2e-2) << "roughness " << roughness << ": A + B of the furnace (within NdotV's rounding to 0.01)";
  }
}

TEST_F(GpuTest, AnEnvironmentFileThatCannotBeReadIsAnErrorNamingIt) {
  const UniformSky sky(1.0f);
  auto sphere = sphereModel({0, 0, 0}, 1.0, 16);
  try {
    render(sphere, R"({"model": {"uri": "m"}, "environment": {"uri": "missing.hdr"}, "output": {"width": 16, "height": 16}})", nullptr,
           &sky);
    FAIL() << "missing.hdr does not exist";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.hdr"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace lucent::test
