// The GPU image against the double-precision reference of shading.md: every surface pixel within
// 1e-3 relative (scene-linear float output), shadows included (the reference casts rays where
// the GPU reads shadow maps), away from a shadow's edge. The reference takes the material's inputs from the
// scene where it states them (factors, a constant thickness), so the G-buffer's precision is
// under test too; from the AOVs only what the surface's geometry or textures give (position,
// the interpolated normal, texels).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

#include <gtest/gtest.h>

#include "environment/builtin_lighting.h"
#include "gpu/shadow_views.h"
#include "gpu_test.h"
#include "model/procedural_mesh.h"
#include "reference_occluders.h"
#include "scene/resolved_scene.h"
#include "shading_reference.h"

namespace lucent::test {
namespace {

struct Comparison {
  size_t surfacePixels = 0, nearShadowEdges = 0, failures = 0;
  double worstRelative = 0;
  std::string firstFailure;
};

// What the scene states of a surface's inputs: its factors and constant thickness, or, where a
// texture or vertex attribute gives one, the AOV's value at `p`.
struct StatedInputs {
  std::optional<glm::dvec3> baseColor, emission, thickness;
};

StatedInputs statedInputs(const ResolvedMaterial& rm, const Primitive& primitive) {
  StatedInputs in;
  const Material& m = rm.base;
  if (!m.baseColor && !primitive.hasColor) in.baseColor = glm::clamp(glm::dvec3(m.baseColorFactor), 0.0, 1.0);
  if (!m.emissive) in.emission = glm::dvec3(m.emissiveFactor) * double(m.emissiveStrength);
  if (!rm.translucency)
    in.thickness = glm::dvec3(0);
  else if (rm.translucency->thickness == ThicknessKind::Constant)
    in.thickness = rm.translucency->constant * rm.translucency->tint;
  return in;
}

// Which lights light each pixel, for the reference (shading.md S1): bit k set where light k's
// visibility (a ray cast, reference_occluders.h) is 1 and it is in front of the surface.
// A pixel within two pixels of one whose bits differ is near a shadow's edge or a terminator,
// where the shadow map's filter gives a fraction (S4), and is not compared.
struct LitPixels {
  std::vector<uint64_t> bits;
  std::vector<std::vector<double>> visibility;  // by pixel, by light
  std::vector<bool> nearEdge;
};

LitPixels litPixels(const RenderedImage& img, const ResolvedScene& scene, const Model& model) {
  const auto &normal = layer(img, Aov::Normal), &position = layer(img, Aov::Position);
  const reference::Occluders occluders(model);
  // The size of a texel of each light's maps at p, as the renderer placed them (S1): what the
  // reference checks is visibility, not placement.
  const ShadowViews views = shadowViews(scene.lights, model.bounds, scene.shadows.resolution, maxShadowViews(scene.shadows.resolution));
  auto texelAt = [&](size_t k, glm::dvec3 p) {
    const int first = views.lights[k].first;
    return first < 0 ? 0.0 : views.views[first].texelAt(p, scene.lights[k].position);
  };
  const size_t n = size_t(img.width) * img.height;
  LitPixels lit{std::vector<uint64_t>(n, 0), std::vector<std::vector<double>>(n), std::vector<bool>(n, false)};
  for (size_t p = 0; p < n; ++p) {
    if (img.rgba[p * 4 + 3] != 1.0f) continue;
    for (size_t k = 0; k < scene.lights.size(); ++k) {
      const Light& light = scene.lights[k];
      const glm::dvec3 toLight = light.type == LightType::Directional ? -light.direction : light.position - at(position, p);
      const double texel = texelAt(k, at(position, p));
      const double v = occluders.visibility(light, at(position, p), at(normal, p), texel);
      lit.visibility[p].push_back(v);
      // A light that casts no shadow needs no terminator either: the direct term is smooth there.
      // In front by more than rounding: a light in the plane of a surface is behind all of it.
      const bool inFront = glm::dot(at(normal, p), glm::normalize(toLight)) > 1e-4;
      if (!light.castShadows || (v > 0 && inFront)) lit.bits[p] |= uint64_t(1) << k;
    }
  }
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) {
          const int nx = std::clamp(x + dx, 0, img.width - 1), ny = std::clamp(y + dy, 0, img.height - 1);
          const size_t p = size_t(y) * img.width + x, q = size_t(ny) * img.width + nx;
          if (img.rgba[q * 4 + 3] == 1.0f && lit.bits[q] != lit.bits[p]) lit.nearEdge[p] = true;
        }
  return lit;
}

// The mesh tangent the reference turns the anisotropy's direction from (N0): the analytic
// models carry one tangent, +X, at every vertex (withUniformTangent), so the interpolated tangent
// is +X at every pixel, as the reference takes it; other models draw no anisotropy here.
constexpr glm::vec4 kUniformTangent{1, 0, 0, 1};

std::shared_ptr<const Model> withUniformTangent(std::shared_ptr<Model> model) {
  for (Vertex& v : model->vertices) v.tangent = kUniformTangent;
  for (Primitive& p : model->primitives) p.hasTangents = true;
  return model;
}

Comparison compareWithReference(const RenderedImage& img, const ResolvedScene& scene, const Model& model) {
  Comparison c;
  const auto &albedo = layer(img, Aov::Albedo), &normal = layer(img, Aov::Normal), &position = layer(img, Aov::Position),
             &thickness = layer(img, Aov::Thickness), &emission = layer(img, Aov::Emission);
  const ResolvedMaterial& rm = scene.materials[model.primitives[0].material];
  const StatedInputs stated = statedInputs(rm, model.primitives[0]);
  reference::MaterialInputs m;
  if (rm.translucency)
    m = {true,
         rm.translucency->power,
         rm.translucency->distortion,
         rm.translucency->ambient,
         rm.translucency->scale,
         rm.translucency->wrap,
         rm.translucency->diffuseScale};
  const reference::EnvironmentInputs studio{studioLighting(), brdfLut()};  // the scenes here light with the default
  const LitPixels lit = litPixels(img, scene, model);
  double peak = 0;
  for (size_t p = 0; p < size_t(img.width) * img.height; ++p) peak = std::max(peak, double(img.rgba[p * 4]));
  for (size_t p = 0; p < size_t(img.width) * img.height; ++p) {
    if (img.rgba[p * 4 + 3] != 1.0f) continue;
    if (lit.nearEdge[p]) {
      ++c.nearShadowEdges;
      continue;
    }
    ++c.surfacePixels;
    reference::SurfaceInputs s{at(position, p),
                               at(normal, p),
                               stated.baseColor.value_or(at(albedo, p)),
                               stated.emission.value_or(at(emission, p)),
                               stated.thickness.value_or(at(thickness, p)),
                               rm.base.metallicFactor,
                               rm.base.roughnessFactor,
                               1.0,
                               rm.base.ior,
                               rm.base.specularFactor,
                               rm.base.specularColorFactor,
                               rm.base.clearcoatFactor,
                               rm.base.clearcoatRoughnessFactor,
                               glm::dvec3(0),
                               glm::dvec3(rm.base.sheenColorFactor),
                               rm.base.sheenRoughnessFactor,
                               rm.base.iridescenceFactor,
                               rm.base.iridescenceIor,
                               rm.base.iridescenceThicknessMaximum,
                               rm.base.anisotropyStrength,
                               rm.base.anisotropyRotation,
                               glm::dvec4(kUniformTangent)};
    const glm::dvec3 expected = reference::shade(s, m, scene, &studio, lit.visibility[p]).total();
    for (int ch = 0; ch < 3; ++ch) {
      const double got = img.rgba[p * 4 + ch];
      // 1e-3 relative, with a floor of 1e-5 of the image's peak for values near zero.
      const double rel = std::abs(got - expected[ch]) / std::max(std::abs(expected[ch]), 1e-5 * std::max(peak, 1e-6));
      c.worstRelative = std::max(c.worstRelative, rel);
      if (rel > 1e-3 && c.failures++ == 0)
        c.firstFailure = "pixel " + std::to_string(p % img.width) + "," + std::to_string(p / img.width) + " channel " + std::to_string(ch) +
                         ": gpu " + std::to_string(got) + " reference " + std::to_string(expected[ch]);
    }
  }
  return c;
}

struct AnalyticCase {
  std::string name;
  std::string camera, lights, material;
  std::string environment = R"({"intensity": 0.8, "rotation": 40})";  // or null: none
  friend void PrintTo(const AnalyticCase& c, std::ostream* os) { *os << c.name; }
};

std::string sceneJson(const AnalyticCase& c) {
  return R"({"model": {"uri": "analytic"}, "camera": )" + c.camera + R"(, "lights": )" + c.lights +
         R"(, "ambient": {"color": [0.9, 1.0, 1.1], "intensity": 0.05}, "environment": )" + c.environment +
         R"(, "materials": [{"match": "*", )" + c.material +
         R"(}], "output": {"width": 96, "height": 96, "format": "exr", "antialias": "none",
           "aovs": ["albedo", "normal", "position", "thickness", "emission"]}})";
}

class AnalyticScenes : public GpuTest, public ::testing::WithParamInterface<AnalyticCase> {
 protected:
  void expectMatchesReference(const std::shared_ptr<const Model>& model, size_t minSurfacePixels) {
    ResolvedScene scene;
    const RenderedFrame img = render(model, sceneJson(GetParam()), &scene);
    const Comparison c = compareWithReference(img, scene, *model);
    EXPECT_GT(c.surfacePixels, minSurfacePixels);
    EXPECT_EQ(c.failures, 0u) << c.firstFailure << " (worst relative error " << c.worstRelative << ")";
  }
};

TEST_P(AnalyticScenes, SphereMatchesReference) { expectMatchesReference(withUniformTangent(sphereModel({0.2, -0.1, 0.3}, 1.3)), 1500); }

TEST_P(AnalyticScenes, PlaneMatchesReference) {
  expectMatchesReference(withUniformTangent(planeModel({0, 0, 0}, {0.3, 1, 0.2}, 3.0)), 500);
}

// The shading of real assets, shadows off: their self-shadowing is held to the ray cast in
// shadow_test.cpp (BunnyShadowsAgreeWithARayCast), where a shadow map's filter is allowed its
// fraction at the edges of small shadows.
TEST_F(GpuTest, SharedAssetMatchesReference) {
  for (const char* asset : {"/LeePerrySmith/LeePerrySmith.glb", "/StanfordBunny-144k/bunny-144k.glb"}) {
    Warnings w;
    const std::string path = assetsDir() + asset;
    auto model = loadModelFile(path, w);
    ResolvedScene scene;
    const RenderedFrame img = render(model, R"({"model": {"uri": "m"}, "camera": {"frame": {"azimuth": 60}},
      "lights": [{"type": "point", "position": [0.3, 0.4, -0.6], "intensity": 2}, {"type": "directional", "direction": [0.2, -1, 0.3]}],
      "materials": [{"match": "*", "baseColorFactor": [0.8, 0.7, 0.6, 1], "metallicFactor": 0, "roughnessFactor": 0.5,
                     "translucency": {"power": 2, "distortion": 0.1, "ambient": 0.05, "thickness": {"value": 0.7}}}],
      "shadows": {"enabled": false},
      "output": {"width": 128, "height": 128, "format": "exr", "antialias": "none",
                 "aovs": ["albedo", "normal", "position", "thickness", "emission"]}})",
                                     &scene);
    const Comparison c = compareWithReference(img, scene, *model);
    EXPECT_GT(c.surfacePixels, 2000u) << asset;
    EXPECT_EQ(c.failures, 0u) << asset << ": " << c.firstFailure << " (worst relative error " << c.worstRelative << ")";
  }
}

// An 8-bit file keeps the Display G-buffer targets (shading.md, "Precision"): the display
// colour they give stays within half an 8-bit step of the Float targets' (a 16-bit PNG's), dark
// and saturated base colours, translucency, emission and the sheen, clear coat, iridescence and
// anisotropy layers included.
TEST_F(GpuTest, DisplayPrecisionStaysUnderHalfAnEightBitStep) {
  auto model = sphereModel({0, 0, 0}, 1.0);
  for (const char* material : {R"("baseColorFactor": [0.02, 0.005, 0.3, 1], "roughnessFactor": 0.4, "emissiveFactor": [0.003, 0, 0])",
                               R"("baseColorFactor": [0.7, 0.5, 0.3, 1], "roughnessFactor": 0.5, "metallicFactor": 0.3)",
                               R"("baseColorFactor": [0.9, 0.6, 0.5, 1], "translucency": {"power": 3, "distortion": 0.3, "scale": 2,
                                  "tint": [1, 0.4, 0.1], "thickness": {"value": 0.03}})",
                               R"("baseColorFactor": [0.1, 0.05, 0.2, 1], "roughnessFactor": 0.8, "sheenColorFactor": [0.8, 0.6, 0.9],
                                  "sheenRoughnessFactor": 0.3, "clearcoatFactor": 0.6, "clearcoatRoughnessFactor": 0.2,
                                  "iridescenceFactor": 0.8, "iridescenceThicknessMaximum": 450, "anisotropyStrength": 0.7,
                                  "anisotropyRotation": 0.5)"}) {
    auto scene = [&](int bitDepth) {
      return R"({"model": {"uri": "m"}, "camera": {"frame": {"azimuth": 20}},
        "lights": [{"type": "point", "position": [0.5, 1, 3], "intensity": 12}, {"type": "directional", "direction": [0.1, 0, 1], "intensity": 3}],
        "materials": [{"match": "*", )" +
             std::string(material) + R"(}],
        "output": {"width": 96, "height": 96, "format": "png", "bitDepth": )" +
             std::to_string(bitDepth) + R"(, "antialias": "none"}})";
    };
    const RenderedFrame display = render(model, scene(8)), wide = render(model, scene(16));
    double worstSteps = 0;
    for (size_t i = 0; i < display.rgba.size(); ++i) worstSteps = std::max(worstSteps, std::abs(display.rgba[i] - wide.rgba[i]) * 255.0);
    EXPECT_LT(worstSteps, 0.5) << material;
  }
}

// The output chain of scene.md: exposure, tone map "none" (clamp), sRGB, rounding, and a
// background that is only encoded.
TEST_F(GpuTest, DisplayEncodingOfAnEmissivePlane) {
  auto model = planeModel({0, 0, 0}, {0, 0, 1}, 1.0);
  const RenderedFrame img = render(model, R"({"model": {"uri": "m"}, "camera": {"position": [0, 0, 3], "target": [0, 0, 0], "yfov": 50},
    "lights": [], "ambient": {"intensity": 0},
    "materials": [{"match": "*", "baseColorFactor": [0, 0, 0, 1], "emissiveFactor": [0.1, 0.2, 0.4]}],
    "output": {"width": 64, "height": 64, "format": "png", "tonemap": "none", "exposure": 1, "antialias": "none",
               "background": [1, 1, 1, 1]}})");
  auto srgb = [](double c) { return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055; };
  const size_t centre = (32 * 64 + 32) * 4, corner = 0;
  for (int ch = 0; ch < 3; ++ch) {
    const double emitted[3] = {0.1, 0.2, 0.4};
    EXPECT_NEAR(img.rgba[centre + ch], srgb(std::min(1.0, emitted[ch] * 2.0)), 2e-4) << ch;
    EXPECT_NEAR(img.rgba[corner + ch], 1.0f, 1e-6) << "background [1,1,1,1] is pure white (255 once quantised)";
  }
  EXPECT_EQ(img.rgba[centre + 3], 1.0f);
  EXPECT_EQ(img.rgba[corner + 3], 1.0f);
}

TEST_F(GpuTest, TransparentBackgroundHasZeroAlphaAndAovsAreZeroThere) {
  auto model = sphereModel({0, 0, 0}, 0.5, 16);
  const RenderedFrame img = render(model, R"({"model": {"uri": "m"}, "camera": {"frame": {"padding": 0.3}},
    "output": {"width": 32, "height": 32, "format": "exr", "aovs": ["albedo", "depth"]}})");
  EXPECT_EQ(img.rgba[3], 0.0f);
  for (const auto& [aov, data] : img.aovs)
    for (int c = 0; c < 4; ++c) EXPECT_EQ(data[c], 0.0f);
}

const std::string kTranslucent =
    R"("baseColorFactor": [0.9, 0.6, 0.5, 1], "metallicFactor": 0.1, "roughnessFactor": 0.6,
       "translucency": {"power": 3, "distortion": 0.3, "ambient": 0.1, "scale": 1.5, "tint": [1, 0.5, 0.25], "thickness": {"value": [0.9, 0.7, 0.5]}})";
// T5's wrap, wide enough that the band past the terminator covers many pixels, and a medium's
// diffuse reflectance above its albedo's.
const std::string kWrapped =
    R"("baseColorFactor": [0.8, 0.5, 0.4, 1], "metallicFactor": 0, "roughnessFactor": 0.5,
       "translucency": {"power": 8, "distortion": 0.1, "scale": 0.5, "wrap": [0.5, 0.25, 0.1], "diffuseScale": 1.25,
                        "thickness": {"value": 0.6}})";
// KHR_materials_ior and KHR_materials_specular (F1): a sapphire's index, a coloured and weakened
// dielectric reflection, on a partly metallic surface so that both halves of F2 count.
const std::string kSpecular =
    R"("baseColorFactor": [0.2, 0.3, 0.6, 1], "metallicFactor": 0.25, "roughnessFactor": 0.3, "ior": 1.76,
       "specularFactor": 0.6, "specularColorFactor": [1.5, 0.8, 0.3])";
// KHR_materials_clearcoat (C0-C4): a smooth coat over a rough, partly metallic base, so that
// both lobes and the cover's take from every term count.
const std::string kCoated =
    R"("baseColorFactor": [0.7, 0.1, 0.1, 1], "metallicFactor": 0.3, "roughnessFactor": 0.7, "emissiveFactor": [0.02, 0, 0],
       "clearcoatFactor": 0.8, "clearcoatRoughnessFactor": 0.15)";
// KHR_materials_sheen (H0-H5): a velvet's sheen over a dark, rough base, seen and lit at
// grazing angles where the sheen is strongest.
const std::string kSheen =
    R"("baseColorFactor": [0.15, 0.05, 0.3, 1], "metallicFactor": 0, "roughnessFactor": 0.8,
       "sheenColorFactor": [0.9, 0.7, 1.0], "sheenRoughnessFactor": 0.45)";
// KHR_materials_iridescence (K0-K3): a film over a smooth dielectric, thick enough for its
// second order of colours, and one over a metal, whose base index the film's Fresnel reads.
const std::string kIridescent =
    R"("baseColorFactor": [0.05, 0.05, 0.08, 1], "metallicFactor": 0, "roughnessFactor": 0.25,
       "iridescenceFactor": 1, "iridescenceIor": 1.33, "iridescenceThicknessMaximum": 550)";
const std::string kIridescentMetal =
    R"("baseColorFactor": [0.8, 0.6, 0.3, 1], "metallicFactor": 1, "roughnessFactor": 0.35,
       "iridescenceFactor": 0.7, "iridescenceIor": 1.8, "iridescenceThicknessMaximum": 300)";
// KHR_materials_anisotropy (N0-N4): brushed metal, its highlight stretched along the tangent,
// and a dielectric whose direction is turned 60 degrees from it.
const std::string kBrushedMetal =
    R"("baseColorFactor": [0.9, 0.85, 0.8, 1], "metallicFactor": 1, "roughnessFactor": 0.3, "anisotropyStrength": 0.8)";
const std::string kTurnedAnisotropy =
    R"("baseColorFactor": [0.2, 0.3, 0.6, 1], "metallicFactor": 0, "roughnessFactor": 0.15, "anisotropyStrength": 0.5,
       "anisotropyRotation": 1.0471976)";
const std::string kOpaque =
    R"("baseColorFactor": [0.3, 0.8, 0.4, 1], "metallicFactor": 0.7, "roughnessFactor": 0.4, "emissiveFactor": [0.02, 0.01, 0.0])";

INSTANTIATE_TEST_SUITE_P(
    ShadingMd, AnalyticScenes,
    ::testing::Values(
        AnalyticCase{"BackLitDirectionalPerspective", R"({"position": [0.5, 0.8, 5], "target": [0, 0, 0]})",
                     R"([{"type": "directional", "direction": [0.1, -0.2, 1], "intensity": 4}])", kTranslucent},
        AnalyticCase{"FrontLitDirectionalOrthographic",
                     R"({"position": [0, 2, 5], "target": [0, 0, 0], "projection": "orthographic", "ymag": 2})",
                     R"([{"type": "directional", "direction": [-0.3, -0.5, -1], "intensity": 3}])", kTranslucent},
        AnalyticCase{"PointLightsWithRange", R"({"frame": {"azimuth": 40, "elevation": 25}})",
                     R"([{"type": "point", "position": [0, 0.5, -2.5], "intensity": 30, "range": 6, "color": [1, 0.8, 0.6]},
                         {"type": "point", "position": [2, 2, 2], "intensity": 15}])",
                     kTranslucent},
        AnalyticCase{
            "SpotLights", R"({"frame": {"azimuth": -30, "elevation": 10}})",
            R"([{"type": "spot", "position": [0, 1, -4], "direction": [0, -0.2, 1], "innerConeAngle": 10, "outerConeAngle": 30, "intensity": 60, "translucencyScale": 2},
                         {"type": "spot", "position": [3, 3, 3], "direction": [-1, -1, -1], "outerConeAngle": 20, "intensity": 40}])",
            kTranslucent},
        // T5: a key from the side, so that the wrap's band past the terminator faces the camera.
        AnalyticCase{"WrappedDiffusionPastTheTerminator", R"({"position": [0, 0, 5], "target": [0, 0, 0]})",
                     R"([{"type": "directional", "direction": [-1, -0.1, -0.5], "intensity": 3}])", kWrapped},
        // Issue 13's look-dev case: a coloured dielectric, front-lit by a point light.
        AnalyticCase{"FrontLitColouredPointLight", R"({"position": [0, 0, 5], "target": [0, 0, 0]})",
                     R"([{"type": "point", "position": [0.5, 1, 4], "intensity": 20}])",
                     R"("baseColorFactor": [0.7, 0.5, 0.3, 1], "metallicFactor": 0, "roughnessFactor": 0.5)"},
        AnalyticCase{
            "ColouredSpecularWithIor", R"({"frame": {"azimuth": 25, "elevation": 15}})",
            R"([{"type": "point", "position": [1.5, 2, 3], "intensity": 25}, {"type": "directional", "direction": [0.3, -0.4, -1], "intensity": 2}])",
            kSpecular},
        AnalyticCase{
            "ClearcoatOverARoughBase", R"({"frame": {"azimuth": -20, "elevation": 20}})",
            R"([{"type": "point", "position": [1.5, 2, 3], "intensity": 25}, {"type": "spot", "position": [-2, 1, 2], "direction": [1, -0.5, -1], "outerConeAngle": 35, "intensity": 30}])",
            kCoated},
        AnalyticCase{
            "TranslucentUnderAClearcoat", R"({"position": [0.5, 0.8, 5], "target": [0, 0, 0]})",
            R"([{"type": "directional", "direction": [0.1, -0.2, 1], "intensity": 4}, {"type": "point", "position": [2, 2, 2], "intensity": 15}])",
            kTranslucent + R"(, "clearcoatFactor": 1, "clearcoatRoughnessFactor": 0.05)"},
        // Unshadowed: the sheen peaks where light grazes, which is the shadow maps' terminator band,
        // where PCF's soft edge reaches past the two pixels the comparison leaves out and shadows
        // the peak by up to 0.4 % (shadow_test.cpp holds the maps to the ray cast).
        AnalyticCase{
            "SheenedVelvetAtGrazingLight", R"({"frame": {"azimuth": 30, "elevation": 10}})",
            R"([{"type": "directional", "direction": [-1, -0.2, 0.3], "intensity": 3, "castShadows": false}, {"type": "point", "position": [0, 2, -3], "intensity": 20, "castShadows": false}])",
            kSheen},
        // Without an environment the sheen's albedo still comes from the BRDF table (H5).
        AnalyticCase{"SheenedVelvetWithoutAnEnvironment", R"({"frame": {"azimuth": 30, "elevation": 10}})",
                     R"([{"type": "point", "position": [0, 2, -3], "intensity": 20, "castShadows": false},
                         {"type": "directional", "direction": [0.2, -0.3, -1], "intensity": 2, "castShadows": false}])",
                     kSheen, "null"},
        // Every layer at once: a translucent base under a sheen under a clear coat.
        AnalyticCase{
            "TranslucentUnderASheenAndAClearcoat", R"({"position": [0.5, 0.8, 5], "target": [0, 0, 0]})",
            R"([{"type": "directional", "direction": [0.1, -0.2, 1], "intensity": 4}, {"type": "point", "position": [2, 2, 2], "intensity": 15}])",
            kTranslucent +
                R"(, "sheenColorFactor": [0.6, 0.6, 0.5], "sheenRoughnessFactor": 0.7, "clearcoatFactor": 0.5, "clearcoatRoughnessFactor": 0.3)"},
        AnalyticCase{
            "IridescentFilmOverADielectric", R"({"frame": {"azimuth": 15, "elevation": 20}})",
            R"([{"type": "point", "position": [1.5, 2, 3], "intensity": 25}, {"type": "directional", "direction": [0.3, -0.4, -1], "intensity": 2}])",
            kIridescent},
        AnalyticCase{"IridescentFilmOverAMetal", R"({"frame": {"azimuth": -35, "elevation": 25}})",
                     R"([{"type": "spot", "position": [-2, 1, 2], "direction": [1, -0.5, -1], "outerConeAngle": 35, "intensity": 30}])",
                     kIridescentMetal},
        AnalyticCase{
            "BrushedMetalUnderPointAndSpotLights", R"({"frame": {"azimuth": 20, "elevation": 25}})",
            R"([{"type": "point", "position": [1.5, 2, 3], "intensity": 25}, {"type": "spot", "position": [-2, 1, 2], "direction": [1, -0.5, -1], "outerConeAngle": 35, "intensity": 30}])",
            kBrushedMetal},
        // Unshadowed: with shadows one pixel of the directional light's terminator, past the two
        // the comparison leaves out, is 0.44 % under the reference in every channel (PCF's edge).
        AnalyticCase{"TurnedAnisotropyWithoutAnEnvironment", R"({"frame": {"azimuth": -25, "elevation": 15}})",
                     R"([{"type": "point", "position": [1, 2.5, 3], "intensity": 30, "castShadows": false},
                         {"type": "directional", "direction": [0.3, -0.4, -1], "intensity": 2, "castShadows": false}])",
                     kTurnedAnisotropy, "null"},
        AnalyticCase{"OpaqueMetalEveryLightType", R"({"frame": {"azimuth": 10, "elevation": 30, "projection": "orthographic"}})",
                     R"([{"type": "directional", "direction": [0, -1, -1], "intensity": 2},
                         {"type": "point", "position": [1, 2, 3], "intensity": 20},
                         {"type": "spot", "position": [-2, 2, 2], "direction": [1, -1, -1], "outerConeAngle": 40, "intensity": 30}])",
                     kOpaque}),
    [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace lucent::test
