// Error against time, measured against the physics (issue 25, docs/quality.md, presets.md):
// on the fit's held-out views (tests/fit, the bunny and the knot, which no fit trained on),
// each medium's preset at lucent's quality settings, one knob at a time from the preset's own,
// and Cycles at fewer samples, each point its relative RMSE against the 512-sample Cycles
// reference over the fit's mask (lucent fit's error, docs/presets.md) and its seconds:
//   lucent   the preset as shipped (the manifests' vertex bake of 64 rays, 1024² shadow maps,
//            no antialiasing, as the fit measures), then bake rays 16, 256, 1024, shadow maps
//            256², 2048² and none, antialias fxaa and ssaa4; timed warm in this process, the
//            median of three frames, with the bake kept (a re-render reads it from memory) and
//            done afresh;
//   Cycles   the renders at each sample count in SERIES-DIR (MEDIUM-VIEW-Nspp.exr, with the
//            seconds Blender took in MEDIUM-VIEW-Nspp.json; bench/physics_error_vs_time.sh
//            renders them in one run, so that their times compare).
// One CSV row a point and view: medium, view, renderer, setting, seconds, relative.
//   build/bench/physics_error_bench SERIES-DIR [MEDIUM...]   (default: every medium of media.json)
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/file_resolver.h"
#include "fit/translucency_fit.h"
#include "gpu/renderer.h"
#include "pipeline/scene_render.h"

namespace {

using namespace lucent;
namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kFitDir = LUCENT_FIT_DIR;
constexpr int kCyclesSamples[] = {1, 4, 16, 64, 256};

json readJson(const fs::path& path) {
  std::ifstream in(path);
  return json::parse(in);
}

// A quality setting: its name and what it changes in the scene the fit renders.
struct Setting {
  const char* name;
  std::function<void(json&)> apply;
};

json& bakeOf(json& scene) { return scene["materials"][0]["translucency"]["thickness"]["bake"]; }

const std::vector<Setting>& settings() {
  static const std::vector<Setting> all = {
      {"preset", [](json&) {}},
      {"bake 16 rays", [](json& s) { bakeOf(s)["samples"] = 16; }},
      {"bake 256 rays", [](json& s) { bakeOf(s)["samples"] = 256; }},
      {"bake 1024 rays", [](json& s) { bakeOf(s)["samples"] = 1024; }},
      {"shadow maps 256", [](json& s) { s["shadows"]["resolution"] = 256; }},
      {"shadow maps 2048", [](json& s) { s["shadows"]["resolution"] = 2048; }},
      {"no shadows", [](json& s) { s["shadows"]["enabled"] = false; }},
      {"fxaa", [](json& s) { s["output"]["antialias"] = "fxaa"; }},
      {"ssaa4", [](json& s) { s["output"]["antialias"] = "ssaa4"; }},
  };
  return all;
}

struct Point {
  double seconds, relative;
};

class HeldOutView {
 public:
  HeldOutView(const FitView& view, std::vector<uint8_t> mask, Renderer& renderer)
      : view_(view), mask_(std::move(mask)), renderer_(renderer), files_(view.sceneDir.string()) {}

  // The scene at `setting`: its error, and its time with the bake kept and done afresh.
  std::pair<Point, Point> lucent(const std::string& medium, const Setting& setting) {
    // The preset's parameters, as the fit recorded its error with them: by name, the fit scene's
    // own bake keys (its meanFreePath, the transmittance law's starting point) would replace the
    // preset's, as a scene's keys beside a preset do.
    json scene = sceneWithTranslucency(view_.scene, translucencyPresets()[medium]);
    setting.apply(scene);
    const SceneDescription description = parseSceneJson(scene);
    ThicknessBakes kept(nullptr);
    const RenderedScene first = renderScene(description, view_.model, kept, renderer_, files_);
    const double relative = imageError(first.frame.rgba, view_.reference, mask_).relative;
    const auto seconds = [&](TranslucencyFit::Bake bake) {
      return TranslucencyFit::sceneMs(description, view_, renderer_, kept, bake) / 1000;
    };
    return {{seconds(TranslucencyFit::Bake::Kept), relative}, {seconds(TranslucencyFit::Bake::Afresh), relative}};
  }

  // Cycles' render at `samples` a pixel, if it was made.
  std::optional<Point> cycles(const fs::path& image) const {
    if (!fs::exists(image)) return std::nullopt;
    const LinearImage rgb = readLinearImage(image.string(), view_.reference.width, view_.reference.height);
    const double seconds = readJson(fs::path(image).replace_extension(".json"))["seconds"].get<double>();
    return Point{seconds, imageError(rgb, view_.reference, mask_).relative};
  }

 private:
  const FitView& view_;
  std::vector<uint8_t> mask_;
  Renderer& renderer_;
  DirectoryResolver files_;
};

void row(const std::string& medium, const std::string& view, const char* renderer, const std::string& setting, Point p) {
  std::printf("%s,%s,%s,%s,%.5f,%.5f\n", medium.c_str(), view.c_str(), renderer, setting.c_str(), p.seconds, p.relative);
  std::fflush(stdout);
}

void measureMedium(const std::string& medium, const fs::path& seriesDir, Renderer& renderer) {
  std::vector<FitView> views;
  for (FitView& v : readFitManifest((kFitDir / (medium + ".fit.json")).string()))
    if (v.heldOut) views.push_back(std::move(v));
  TranslucencyFit fit(views, renderer);  // for the masks: the pixels lucent's image covers, edges left out
  for (size_t i = 0; i < fit.views().size(); ++i) {
    const FitView& v = fit.views()[i];
    HeldOutView view(v, fit.mask(i), renderer);
    for (const Setting& s : settings()) {
      const auto [kept, afresh] = view.lucent(medium, s);
      row(medium, v.name, "lucent bake kept", s.name, kept);
      row(medium, v.name, "lucent bake afresh", s.name, afresh);
    }
    for (int samples : kCyclesSamples) {
      const fs::path image = seriesDir / (medium + "-" + v.name + "-" + std::to_string(samples) + "spp.exr");
      if (const std::optional<Point> p = view.cycles(image)) row(medium, v.name, "Cycles", std::to_string(samples) + " spp", *p);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: physics_error_bench SERIES-DIR [MEDIUM...]\n");
    return 2;
  }
  std::vector<std::string> media(argv + 2, argv + argc);
  if (media.empty())
    for (const json& m : readJson(kFitDir / "media.json")["media"]) media.push_back(m["name"]);
  Renderer renderer{RendererOptions{}};
  std::printf("medium,view,renderer,setting,seconds,relative\n");
  for (const std::string& medium : media) measureMedium(medium, argv[1], renderer);
  return 0;
}
