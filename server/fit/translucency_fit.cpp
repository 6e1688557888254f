#include "fit/translucency_fit.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>

#include <nlopt.hpp>

#include "core/bounded_json.h"
#include "core/elapsed.h"
#include "core/error.h"
#include "core/file_resolver.h"
#include "image/image_codec.h"
#include "pipeline/render_request.h"
#include "pipeline/scene_render.h"
#include "scene/resolved_scene.h"

namespace lucent {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Four significant digits: what a preset is written with, and so what every fitted image shows.
double fourDigits(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", v);
  return std::strtod(text, nullptr);  // the double nearest the text, so that JSON prints the text
}

// The bounds of the linear unknowns: scale x tint, and ambient / scale.
constexpr double kMaxTransmission = 10, kMaxShare = 2;

// The bake's length the fit moves: maxDistance, or the transmittance law's longest mean free path.
double bakeLength(const FitParameters& p) {
  return p.transmittance() ? std::max({p.meanFreePath.r, p.meanFreePath.g, p.meanFreePath.b}) : p.maxDistance;
}

// The unknowns BOBYQA moves: power and the bake's length as logarithms (each spans decades),
// distortion, the wrap, the diffuse scale.
std::vector<double> nonlinearPointOf(const FitParameters& p) {
  return {std::log(p.power), p.distortion, std::log(bakeLength(p)), p.wrap, p.diffuseScale};
}

FitParameters withNonlinearPoint(FitParameters p, const std::vector<double>& x) {
  p.power = std::exp(x[0]);
  p.distortion = x[1];
  if (p.transmittance())
    p.meanFreePath *= std::exp(x[2]) / bakeLength(p);
  else
    p.maxDistance = std::exp(x[2]);
  p.wrap = x[3];
  p.diffuseScale = x[4];
  return p;
}

// The widest wrap BOBYQA tries: past it every medium's key-lit views only got worse (issue 25).
constexpr double kMaxWrap = 0.5;
// The diffuse scales it tries: a medium returning from half to twice a Lambert surface's light.
constexpr double kDiffuseScales[2] = {0.5, 2};

// An image's RGB over the pixels of a mask, packed.
std::vector<float> maskedRgb(const float* pixels, int channels, const std::vector<uint8_t>& mask) {
  std::vector<float> out;
  for (size_t p = 0; p < mask.size(); ++p)
    if (mask[p]) out.insert(out.end(), pixels + channels * p, pixels + channels * p + 3);
  return out;
}

// The scene's own translucency (its first translucent override's, preset applied), as the fit's
// starting point; its bake's maxDistance, when null, is lucent's default for the view's model.
FitParameters startOf(const FitView& view) {
  FitParameters p;
  for (const json& m : view.scene.value("materials", json::array())) {
    if (!m.contains("translucency") || !m["translucency"].is_object()) continue;
    const json t = withPreset(m["translucency"]);
    p.power = t.value("power", p.power);
    p.distortion = t.value("distortion", p.distortion);
    const double scale = t.value("scale", 1.0);
    const std::vector<double> tint = t.value("tint", std::vector<double>{1, 1, 1});
    const std::vector<double> wrap = t.value("wrap", std::vector<double>{0, 0, 0});
    p.wrap = *std::max_element(wrap.begin(), wrap.end());
    p.diffuseScale = t.value("diffuseScale", 1.0);
    p.transmission = glm::dvec3(tint[0], tint[1], tint[2]) * scale;
    p.ambientShare = scale > 0 ? t.value("ambient", 0.0) / scale : 0;
    const json bake = t.contains("thickness") ? t["thickness"].value("bake", json::object()) : json::object();
    // The scene's lengths are in metres; the default's, the model's bounds, in its units.
    p.maxDistance = bake.contains("maxDistance") && bake["maxDistance"].is_number()
                        ? bake["maxDistance"].get<double>()
                        : 0.5 * view.model->bounds.radius * parseSceneJson(view.scene).metresPerUnit;
    p.falloff = bake.value("falloff", "none");
    p.law = bake.value("law", "occlusion");
    if (bake.contains("meanFreePath")) {
      const std::vector<double> l = bake["meanFreePath"].get<std::vector<double>>();
      p.meanFreePath = {l[0], l[1], l[2]};
    }
    return p;
  }
  throw InputError("/views/" + view.name, "the scene has no material override with a translucency object: nothing to fit");
}

// The error of an image against its reference, both RGB over the same mask, packed.
ImageError errorOver(const std::vector<float>& image, const std::vector<float>& reference) {
  double squares = 0, referenceSquares = 0;
  for (size_t k = 0; k < reference.size(); ++k) {
    const double d = image[k] - reference[k];
    squares += d * d;
    referenceSquares += double(reference[k]) * reference[k];
  }
  ImageError e;
  if (reference.empty()) return e;
  e.rmse = std::sqrt(squares / reference.size());
  e.relative = referenceSquares > 0 ? std::sqrt(squares / referenceSquares) : 0;
  return e;
}

json readJsonFile(const std::string& path) {
  const std::vector<uint8_t> bytes = readFile(path);
  return parseBoundedJson(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), kMaxSceneDepth, path);
}

}  // namespace

LinearImage readLinearImage(const std::string& path, int width, int height) {
  const std::vector<uint8_t> bytes = readFile(path);
  struct Target {
    LinearImage image;
    int width, height;
  } target{{}, width, height};
  // Told the size before any pixel is decoded: an image not the scene's size is refused unread.
  auto allocate = [](void* context, int w, int h) -> float* {
    auto* t = static_cast<Target*>(context);
    t->image.width = w;
    t->image.height = h;
    if (w != t->width || h != t->height) return nullptr;
    t->image.rgb.assign(size_t(w) * h * 3, 0.0f);
    return t->image.rgb.data();
  };
  const ImageReadRequest request{"exr", bytes.data(), bytes.size(), allocate, nullptr, &target};
  char error[512] = "";
  const bool read = imageReader()(&request, error, sizeof error);
  if (target.image.width != 0 && (target.image.width != width || target.image.height != height))
    throw InputError(path, "the image is " + std::to_string(target.image.width) + "x" + std::to_string(target.image.height) +
                               ", the scene's output " + std::to_string(width) + "x" + std::to_string(height));
  if (!read) throw InputError(path, std::string("image could not be read: ") + error);
  for (float v : target.image.rgb)
    if (!std::isfinite(v)) throw InputError(path, "the image holds a pixel that is not a finite number");
  return target.image;
}

ImageError imageError(const LinearImage& image, const LinearImage& reference, const std::vector<uint8_t>& mask) {
  return errorOver(maskedRgb(image.rgb.data(), 3, mask), maskedRgb(reference.rgb.data(), 3, mask));
}

ImageError imageError(const std::vector<float>& rgba, const LinearImage& reference, const std::vector<uint8_t>& mask) {
  return errorOver(maskedRgb(rgba.data(), 4, mask), maskedRgb(reference.rgb.data(), 3, mask));
}

std::vector<uint8_t> interiorPixels(const RenderedImage& image) {
  const int w = image.width, h = image.height;
  auto covered = [&](int x, int y) { return x >= 0 && y >= 0 && x < w && y < h && image.rgba[4 * (size_t(y) * w + x) + 3] >= 1.0f; };
  std::vector<uint8_t> mask(size_t(w) * h, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      bool all = true;
      for (int dy = -1; dy <= 1 && all; ++dy)
        for (int dx = -1; dx <= 1 && all; ++dx) all = covered(x + dx, y + dy);
      mask[size_t(y) * w + x] = all;
    }
  return mask;
}

std::vector<FitView> readFitManifest(const std::string& path) {
  const fs::path dir = fs::path(path).parent_path();
  const json manifest = readJsonFile(path);
  if (!manifest.is_object() || !manifest.contains("views") || !manifest["views"].is_array() || manifest["views"].empty())
    throw InputError(path + ": /views", "a fit manifest needs a non-empty array of views");
  std::vector<FitView> views;
  const SceneOverrides noOverrides;
  ModelFiles models;
  for (size_t i = 0; i < manifest["views"].size(); ++i) {
    const json& v = manifest["views"][i];
    const std::string where = path + ": /views/" + std::to_string(i);
    if (!v.is_object() || !v.contains("scene") || !v.contains("reference") || !v["scene"].is_string() || !v["reference"].is_string())
      throw InputError(where, "each view needs \"scene\" and \"reference\", paths relative to the manifest");
    FitView view;
    if (v.contains("name") && !v["name"].is_string()) throw InputError(where + "/name", "must be a string");
    view.name = v.value("name", "view-" + std::to_string(i));
    const bool pathSafe =
        !view.name.empty() && view.name.find_first_of("/\\") == std::string::npos && view.name != "." && view.name != "..";
    if (!pathSafe) throw InputError(where + "/name", "must be a file name (it names the view's images): no slash, not . or ..");
    for (const FitView& earlier : views)
      if (earlier.name == view.name) throw InputError(where + "/name", "'" + view.name + "' names an earlier view too");
    if (v.contains("split") && !v["split"].is_string()) throw InputError(where + "/split", "must be \"train\" or \"test\"");
    const std::string split = v.value("split", "train");
    if (split != "train" && split != "test") throw InputError(where + "/split", "must be \"train\" or \"test\"");
    view.heldOut = split == "test";
    const fs::path scenePath = dir / v["scene"].get<std::string>();
    view.scene = readJsonFile(scenePath.string());
    view.sceneDir = scenePath.parent_path();
    // Checked and loaded as `lucent render` loads a scene file: its problems named by the file,
    // its model read once however many views show it (one Model: one GPU scene, one bake BVH).
    Warnings warnings;
    const LoadedRequest loaded = loadScene(noOverrides.parse(view.scene, scenePath.string()), view.sceneDir, noOverrides, models, warnings);
    const OutputDescription& output = loaded.scene.output;
    view.model = loaded.model;
    view.reference = readLinearImage((dir / v["reference"].get<std::string>()).string(), output.width, output.height);
    const json compare = v.value("compare", json::object());
    if (!compare.is_object()) throw InputError(where + "/compare", "must be an object: a label for each image");
    for (const auto& [label, file] : compare.items()) {
      if (!file.is_string()) throw InputError(where + "/compare/" + label, "must be the path of an image");
      view.compare.emplace_back(label, readLinearImage((dir / file.get<std::string>()).string(), output.width, output.height));
    }
    views.push_back(std::move(view));
  }
  return views;
}

json FitParameters::translucency() const {
  const double scale = std::max({transmission.r, transmission.g, transmission.b});
  const glm::dvec3 tint = scale > 0 ? transmission / scale : glm::dvec3(1), wrap = wrapColour();
  const json bake =
      transmittance()
          ? json{{"law", law}, {"meanFreePath", {fourDigits(meanFreePath.r), fourDigits(meanFreePath.g), fourDigits(meanFreePath.b)}}}
          : json{{"maxDistance", fourDigits(maxDistance)}, {"falloff", falloff}};
  return {{"power", fourDigits(power)},
          {"distortion", fourDigits(distortion)},
          {"ambient", fourDigits(ambientShare * scale)},
          {"scale", fourDigits(scale)},
          {"tint", {fourDigits(tint.r), fourDigits(tint.g), fourDigits(tint.b)}},
          {"wrap", {fourDigits(wrap.r), fourDigits(wrap.g), fourDigits(wrap.b)}},
          {"diffuseScale", fourDigits(diffuseScale)},
          {"thickness", {{"bake", bake}}}};
}

glm::dvec3 FitParameters::wrapColour() const { return wrap * meanFreePath / std::max({meanFreePath.r, meanFreePath.g, meanFreePath.b}); }

json sceneWithTranslucency(const json& scene, const json& translucency) {
  json out = scene;
  if (out.contains("materials"))
    for (json& m : out["materials"]) {
      if (m.contains("translucency") && m["translucency"].is_object())
        m["translucency"] = mergeTranslucency(withPreset(m["translucency"]), translucency);
    }
  // What the fit's decomposition of the image into terms needs: scene-linear radiance as the
  // AOVs hold it (no exposure, no anti-aliasing, the beauty layer).
  out["output"]["format"] = "exr";
  out["output"]["exposure"] = 0;
  out["output"]["antialias"] = "none";
  out["output"].erase("layer");
  return out;
}

TranslucencyFit::TranslucencyFit(std::vector<FitView> views, Renderer& renderer) : views_(std::move(views)), renderer_(renderer) {
  for (size_t i = 0; i < views_.size(); ++i) {
    const RenderedFrame frame = render(i, nullptr);
    masks_.push_back(interiorPixels(frame));
    if (views_[i].heldOut) continue;
    TrainingView t{i, maskedRgb(views_[i].reference.rgb.data(), 3, masks_[i]), 0};
    double squares = 0;
    for (float r : t.reference) squares += double(r) * r;
    if (squares <= 0) throw InputError(views_[i].name, "the reference is black over the model: there is nothing to fit to");
    t.weight = 1 / squares;
    training_.push_back(std::move(t));
  }
}

RenderedFrame TranslucencyFit::render(size_t i, const json& translucency, const std::vector<Aov>& aovs) {
  const FitView& v = views_[i];
  json scene = sceneWithTranslucency(v.scene, translucency.is_null() ? json::object() : translucency);
  for (Aov aov : aovs) scene["output"]["aovs"].push_back(aovName(aov));
  const DirectoryResolver files(v.sceneDir.string());
  return renderScene(parseSceneJson(scene), v.model, bakes_, renderer_, files).frame;
}

ImageError TranslucencyFit::error(size_t i, const json& translucency) {
  return imageError(render(i, translucency).rgba, views_[i].reference, masks_[i]);
}

double TranslucencyFit::viewMs(size_t i, const json& translucency, Bake bake) {
  return sceneMs(parseSceneJson(sceneWithTranslucency(views_[i].scene, translucency)), views_[i], renderer_, bakes_, bake);
}

double TranslucencyFit::sceneMs(const SceneDescription& scene, const FitView& view, Renderer& renderer, ThicknessBakes& kept, Bake bake) {
  const DirectoryResolver files(view.sceneDir.string());
  if (bake == Bake::Kept) renderScene(scene, view.model, kept, renderer, files);
  std::vector<double> ms;
  for (int run = 0; run < 3; ++run) {
    ThicknessBakes uncached(nullptr);
    const auto start = std::chrono::steady_clock::now();
    renderScene(scene, view.model, bake == Bake::Afresh ? uncached : kept, renderer, files);
    ms.push_back(msSince(start));
  }
  return median(ms);
}

double TranslucencyFit::trainingError(const FitParameters& p) {
  const json translucency = p.translucency();
  double sum = 0;
  for (const TrainingView& t : training_) {
    const double e = error(t.view, translucency).relative;
    sum += e * e;
  }
  return std::sqrt(sum / training_.size());
}

std::vector<TranslucencyFit::Terms> TranslucencyFit::termsAt(const FitParameters& p) {
  FitParameters unit = p;
  unit.transmission = glm::dvec3(1);
  unit.ambientShare = 0;
  const json backOnly = unit.translucency();
  unit.ambientShare = 1;
  const json withAmbient = unit.translucency();
  std::vector<Terms> terms;
  for (const TrainingView& view : training_) {
    const size_t i = view.view;
    const RenderedFrame first = render(i, backOnly, {Aov::Translucency});
    const RenderedFrame second = render(i, withAmbient);
    Terms t;
    t.back = maskedRgb(first.aovs.at(0).second.data(), 4, masks_[i]);
    const std::vector<float> beauty = maskedRgb(first.rgba.data(), 4, masks_[i]);
    const std::vector<float> ambient = maskedRgb(second.rgba.data(), 4, masks_[i]);
    t.direct.resize(beauty.size());
    t.ambient.resize(beauty.size());
    for (size_t k = 0; k < beauty.size(); ++k) {
      t.direct[k] = beauty[k] - t.back[k];
      t.ambient[k] = ambient[k] - beauty[k];
    }
    terms.push_back(std::move(t));
  }
  return terms;
}

namespace {

// The transmission (scale x tint) that minimises the sum over the training views of their
// squared relative errors at one ambient share: per channel c, with u = back + share x ambient,
// T_c = sum_v w_v sum (u (reference - direct)) / sum_v w_v sum u^2, clamped to its bounds.
TranslucencyFit::LinearPart solveTransmission(const std::vector<TranslucencyFit::TrainingView>& training,
                                              const std::vector<TranslucencyFit::Terms>& terms, double share) {
  glm::dvec3 numerator(0), denominator(0);
  for (size_t v = 0; v < terms.size(); ++v)
    for (size_t k = 0; k < training[v].reference.size(); ++k) {
      const double u = terms[v].back[k] + share * terms[v].ambient[k];
      numerator[k % 3] += training[v].weight * u * (training[v].reference[k] - terms[v].direct[k]);
      denominator[k % 3] += training[v].weight * u * u;
    }
  TranslucencyFit::LinearPart s;
  s.share = share;
  for (int c = 0; c < 3; ++c) s.transmission[c] = denominator[c] > 0 ? std::clamp(numerator[c] / denominator[c], 0.0, kMaxTransmission) : 0;
  for (size_t v = 0; v < terms.size(); ++v) {
    double squares = 0;
    for (size_t k = 0; k < training[v].reference.size(); ++k) {
      const double d =
          terms[v].direct[k] + s.transmission[k % 3] * (terms[v].back[k] + share * terms[v].ambient[k]) - training[v].reference[k];
      squares += d * d;
    }
    s.sumOfSquares += training[v].weight * squares;
  }
  return s;
}

}  // namespace

TranslucencyFit::LinearPart TranslucencyFit::bestLinearPart(const std::vector<Terms>& terms, double startShare) const {
  // The ambient share in one dimension (Sbplx), each point it tries solved for the transmission.
  struct Search {
    const std::vector<TrainingView>& training;
    const std::vector<Terms>& terms;
    LinearPart best;
  } search{training_, terms, {0, glm::dvec3(0), INFINITY}};
  nlopt::opt opt(nlopt::LN_SBPLX, 1);
  opt.set_lower_bounds(0.0);
  opt.set_upper_bounds(kMaxShare);
  opt.set_xtol_abs(1e-4);
  opt.set_maxeval(60);
  opt.set_min_objective(
      [](const std::vector<double>& a, std::vector<double>&, void* data) {
        auto* s = static_cast<Search*>(data);
        const LinearPart part = solveTransmission(s->training, s->terms, a[0]);
        if (part.sumOfSquares < s->best.sumOfSquares) s->best = part;
        return part.sumOfSquares;
      },
      &search);
  std::vector<double> a{std::clamp(startShare, 0.0, kMaxShare)};
  double squares = 0;
  try {
    opt.optimize(a, squares);
  } catch (const nlopt::roundoff_limited&) {
    // Sbplx stopped where rounding hides further progress: the search holds its best point.
  }
  return search.best;
}

TranslucencyFit::Result TranslucencyFit::fit(const std::vector<std::string>& falloffs, int evaluations) {
  if (training_.empty()) throw InputError("views", "every view is held out: nothing to fit to");
  const FitView& first = views_[training_[0].view];
  const FitParameters start = startOf(first);
  const double radius = first.model->bounds.radius;
  // Bounds wide enough for every medium tried, narrow enough that BOBYQA's first steps land on
  // images that differ.
  const std::vector<double> lower{std::log(0.1), -2, std::log(radius / 500), 0, kDiffuseScales[0]};
  const std::vector<double> upper{std::log(128.0), 4, std::log(20 * radius), kMaxWrap, kDiffuseScales[1]};
  struct Search {
    TranslucencyFit* fit;
    FitParameters from;  // the falloff being tried, and where it starts
    FitParameters best;  // of every falloff tried
    double bestSquares = INFINITY;
    int calls = 0;
    std::exception_ptr failure;  // what a render threw: NLopt would turn it into "nlopt failure"
  } search{this};
  auto objective = [](const std::vector<double>& x, std::vector<double>&, void* data) -> double {
    auto* s = static_cast<Search*>(data);
    ++s->calls;
    FitParameters p = withNonlinearPoint(s->from, x);
    std::vector<Terms> terms;
    try {
      terms = s->fit->termsAt(p);
    } catch (...) {
      s->failure = std::current_exception();
      throw nlopt::forced_stop();
    }
    const LinearPart linear = s->fit->bestLinearPart(terms, p.ambientShare);
    p.ambientShare = linear.share;
    p.transmission = linear.transmission;
    if (linear.sumOfSquares < s->bestSquares) {
      s->bestSquares = linear.sumOfSquares;
      s->best = p;
    }
    return linear.sumOfSquares;
  };
  for (const std::string& falloff : falloffs) {
    search.from = start;
    if (falloff == "transmittance") {
      search.from.law = falloff;
    } else {
      search.from.law = "occlusion";
      search.from.falloff = falloff;
    }
    nlopt::opt opt(nlopt::LN_BOBYQA, lower.size());
    opt.set_lower_bounds(lower);
    opt.set_upper_bounds(upper);
    opt.set_maxeval(evaluations);
    opt.set_xtol_rel(1e-3);
    opt.set_min_objective(objective, &search);
    std::vector<double> x = nonlinearPointOf(search.from);
    for (size_t k = 0; k < x.size(); ++k) x[k] = std::clamp(x[k], lower[k], upper[k]);
    double value = 0;
    try {
      opt.optimize(x, value);
    } catch (const nlopt::roundoff_limited&) {
      // BOBYQA stopped where rounding hides further progress: the search holds its best point.
    } catch (const nlopt::forced_stop&) {
      std::rethrow_exception(search.failure);
    }
  }
  if (!std::isfinite(search.bestSquares)) throw std::runtime_error("the fit found no point with a finite error");
  Result result;
  result.best = search.best;
  result.evaluations = search.calls;
  result.trainingError = trainingError(result.best);  // of the written, rounded values
  return result;
}

}  // namespace lucent
