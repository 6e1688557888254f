// The translucency fit (server/fit/translucency_fit.h) and the presets it made (docs/presets.md):
// the fitter finds parameters it knows the answer for, and every shipped preset still reaches,
// against the committed Cycles references, the error recorded when it was fitted.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "fit/translucency_fit.h"
#include "scene/scene_description.h"

namespace lucent {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kFitDir = LUCENT_FIT_DIR;

class TranslucencyFitTest : public ::testing::Test {
 protected:
  static Renderer& renderer() {
    static Renderer r = [] {
      RendererOptions o;
      o.vulkan.validation = true;
      return Renderer(o);
    }();
    return r;
  }
  void SetUp() override { before_ = renderer().validationMessageCount(); }
  void TearDown() override { EXPECT_EQ(renderer().validationMessageCount(), before_) << "Vulkan validation messages"; }

 private:
  uint32_t before_ = 0;
};

json readJson(const fs::path& path) {
  std::ifstream in(path);
  return json::parse(in);
}

LinearImage rgbOf(const RenderedFrame& frame) {
  LinearImage image{frame.width, frame.height, std::vector<float>(size_t(frame.width) * frame.height * 3)};
  for (size_t p = 0; p < image.rgb.size() / 3; ++p)
    for (int c = 0; c < 3; ++c) image.rgb[3 * p + c] = frame.rgba[4 * p + c];
  return image;
}

// References lucent made itself with known parameters: the fit must find parameters whose images
// match them, on the views it trained on and on one it did not see.
TEST_F(TranslucencyFitTest, FindsTheParametersThatMadeItsReferences) {
  std::vector<FitView> views;
  for (FitView& v : readFitManifest((kFitDir / "skin.fit.json").string()))
    if (v.name == "sphere-back" || v.name == "head-back" || v.name == "bunny-back") views.push_back(std::move(v));
  ASSERT_EQ(views.size(), 3u);
  FitParameters truth;
  truth.power = 9;
  truth.distortion = 0.4;
  truth.transmission = {1.5, 0.6, 0.3};
  truth.ambientShare = 0.2;
  truth.maxDistance = 0.012;
  truth.falloff = "linear";
  truth.wrap = 0.2;
  truth.diffuseScale = 0.85;
  // The wrap's colour is shaped by the scene's meanFreePath, as the fit's is.
  const std::vector<double> shape = views[0].scene["materials"][0]["translucency"]["thickness"]["bake"]["meanFreePath"];
  truth.meanFreePath = {shape[0], shape[1], shape[2]};
  {
    TranslucencyFit maker(views, renderer());
    for (size_t i = 0; i < views.size(); ++i) views[i].reference = rgbOf(maker.render(i, truth.translucency()));
  }
  TranslucencyFit fit(views, renderer());
  const double before = fit.error(0, nullptr).relative;
  const TranslucencyFit::Result result = fit.fit({"linear"}, 120);
  EXPECT_GT(before, 0.15) << "the scene's own translucency is already the answer: the test shows nothing";
  EXPECT_LT(result.trainingError, 0.03);
  EXPECT_NEAR(result.best.wrap, truth.wrap, 0.05);
  EXPECT_NEAR(result.best.diffuseScale, truth.diffuseScale, 0.05);
  for (size_t i = 0; i < views.size(); ++i) EXPECT_LT(fit.error(i, result.best.translucency()).relative, 0.03) << views[i].name;
}

// Each preset by name, over the committed references, against the error `lucent fit` recorded
// for it (tests/fit/results/MEDIUM.json, made by scripts/fit/fit_presets.sh).
TEST_F(TranslucencyFitTest, ShippedPresetsReachTheirRecordedError) {
  int checked = 0;
  for (const auto& [medium, _] : translucencyPresets().items()) {
    SCOPED_TRACE(medium);
    const json recorded = readJson(kFitDir / "results" / (medium + ".json"));
    EXPECT_EQ(recorded["translucency"], translucencyPresets()[medium]) << "the schema's preset is not the one fitted";
    TranslucencyFit fit(readFitManifest((kFitDir / (medium + ".fit.json")).string()), renderer());
    for (size_t i = 0; i < fit.views().size(); ++i) {
      const auto row =
          std::find_if(recorded["views"].begin(), recorded["views"].end(), [&](const json& r) { return r["name"] == fit.views()[i].name; });
      ASSERT_NE(row, recorded["views"].end()) << fit.views()[i].name;
      // The preset's parameters (equal to the schema's, checked above): by name, the fit scene's
      // own bake keys (its meanFreePath, the transmittance law's starting point) would replace
      // the preset's, as a scene's keys beside a preset do.
      const double error = fit.error(i, translucencyPresets()[medium]).relative;
      EXPECT_LE(error, (*row)["fitted"]["relative"].get<double>() + 0.002) << fit.views()[i].name;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 88);  // 11 media, 8 views each
}

}  // namespace
}  // namespace lucent
