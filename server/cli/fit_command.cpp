#include "cli/fit_command.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "cli/command_line.h"
#include "fit/translucency_fit.h"
#include "image/image_output.h"

namespace lucent {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct FitArgs {
  std::string manifest, output, imagesDir, falloff = "both";
  int evaluations = 60;
};

std::optional<FitArgs> parseFitArgs(const std::vector<std::string>& args) {
  CLI::App app(
      "Fits a translucency object (power, distortion, ambient, scale, tint, wrap, diffuse scale, and the bake: the occlusion law's "
      "maxDistance and "
      "falloff, or "
      "the transmittance law's mean free path) to reference "
      "renders: the manifest lists views, each a scene, its reference EXR and its split (train or test); the fit minimises the RMS "
      "over the training views of the relative RMSE on the pixels the model covers, and reports every view with the scene's own "
      "translucency and the fitted one (docs/presets.md).",
      "fit");
  FitArgs r;
  app.add_option("manifest", r.manifest, "the fit manifest (.json)")->required();
  app.add_option("-o,--output", r.output, "write the result as JSON here");
  app.add_option("--images", r.imagesDir, "write each view's default and fitted render here (NAME-default.exr, NAME-fitted.exr)");
  app.add_option("--evaluations", r.evaluations, "points BOBYQA tries a bake (two renders of the training set each)")
      ->check(CLI::Range(10, 100000))
      ->capture_default_str();
  app.add_option("--falloff", r.falloff,
                 "the bakes tried: the occlusion law's falloff none, linear or both; transmittance (the law, from the scene's "
                 "meanFreePath); all three")
      ->check(CLI::IsMember({"none", "linear", "both", "transmittance", "all"}))
      ->capture_default_str();
  if (parseArguments(app, args)) return std::nullopt;
  return r;
}

json errorJson(const ImageError& e) { return {{"rmse", e.rmse}, {"relative", e.relative}}; }

void writeViewImage(TranslucencyFit& fit, size_t i, const json& translucency, const fs::path& path) {
  const RenderedFrame frame = fit.render(i, translucency);
  OutputDescription output;
  output.format = ImageFormat::Exr;
  writeImage(frame, output.encoding(), path.string());
}

// Every view with the scene's own translucency and with the fitted one, the comparisons each
// view lists, and what lucent takes for the view, baked afresh and with the bake kept.
json report(TranslucencyFit& fit, const json& fitted, const std::string& imagesDir) {
  json views = json::array();
  for (size_t i = 0; i < fit.views().size(); ++i) {
    const FitView& v = fit.views()[i];
    json row{{"name", v.name},
             {"split", v.heldOut ? "test" : "train"},
             {"default", errorJson(fit.error(i, nullptr))},
             {"fitted", errorJson(fit.error(i, fitted))},
             {"lucentMs", fit.viewMs(i, fitted, TranslucencyFit::Bake::Afresh)},
             {"lucentKeptBakeMs", fit.viewMs(i, fitted, TranslucencyFit::Bake::Kept)}};
    for (const auto& [label, image] : v.compare) row["compare"][label] = errorJson(imageError(image, v.reference, fit.mask(i)));
    if (!imagesDir.empty()) {
      writeViewImage(fit, i, nullptr, fs::path(imagesDir) / (v.name + "-default.exr"));
      writeViewImage(fit, i, fitted, fs::path(imagesDir) / (v.name + "-fitted.exr"));
    }
    views.push_back(row);
  }
  return views;
}

void printTable(const json& views) {
  std::vector<std::string> labels;  // every comparison any view lists, in order
  for (const json& v : views) {
    const json compare = v.value("compare", json::object());
    for (const auto& [label, _] : compare.items())
      if (std::find(labels.begin(), labels.end(), label) == labels.end()) labels.push_back(label);
  }
  std::printf("%-16s %-6s %9s %9s", "view", "split", "default", "fitted");
  for (const std::string& label : labels) std::printf(" %*s", int(std::max<size_t>(label.size(), 9)), label.c_str());
  std::printf(" %10s %10s\n", "lucent ms", "kept bake");
  for (const json& v : views) {
    std::printf("%-16s %-6s %8.1f%% %8.1f%%", v["name"].get<std::string>().c_str(), v["split"].get<std::string>().c_str(),
                100 * v["default"]["relative"].get<double>(), 100 * v["fitted"]["relative"].get<double>());
    for (const std::string& label : labels) {
      const int width = int(std::max<size_t>(label.size(), 9));
      if (v.contains("compare") && v["compare"].contains(label))
        std::printf(" %*.1f%%", width - 1, 100 * v["compare"][label]["relative"].get<double>());
      else
        std::printf(" %*s", width, "-");
    }
    std::printf(" %10.1f %10.1f\n", v["lucentMs"].get<double>(), v["lucentKeptBakeMs"].get<double>());
  }
}

}  // namespace

int fitCommand(const std::vector<std::string>& args) {
  const std::optional<FitArgs> a = parseFitArgs(args);
  if (!a) return 0;
  if (!a->imagesDir.empty()) fs::create_directories(a->imagesDir);
  const auto start = std::chrono::steady_clock::now();
  Renderer renderer{RendererOptions{}};
  TranslucencyFit fit(readFitManifest(a->manifest), renderer);
  const std::vector<std::string> falloffs = a->falloff == "both"  ? std::vector<std::string>{"none", "linear"}
                                            : a->falloff == "all" ? std::vector<std::string>{"none", "linear", "transmittance"}
                                                                  : std::vector{a->falloff};
  const TranslucencyFit::Result result = fit.fit(falloffs, a->evaluations);
  const json fitted = result.best.translucency();
  const double fitSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const json views = report(fit, fitted, a->imagesDir);
  const json out{{"translucency", fitted},
                 {"trainingError", result.trainingError},
                 {"evaluations", result.evaluations},
                 {"fitSeconds", fitSeconds},
                 {"views", views}};
  printTable(views);
  std::printf("fitted in %.1f s, %d evaluations of the training set: %s\n", fitSeconds, result.evaluations, fitted.dump().c_str());
  if (!a->output.empty())
    writeFileAtomically(a->output, [&] {
      const std::string text = out.dump(2) + "\n";
      return std::vector<uint8_t>(text.begin(), text.end());
    }());
  return 0;
}

}  // namespace lucent
