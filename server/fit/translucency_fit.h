#pragma once
// The fit of lucent's translucency to reference renders (issue 16, docs/presets.md). The talk's
// model has no physical parameters: power, distortion, ambient, scale, tint and the thickness
// bake's maxDistance and falloff are tuned by eye. A fit finds the values that bring lucent's
// images closest to a physically based renderer's images of the same scenes (Cycles' random
// walk, scripts/fit/cycles_reference.py), and measures how close they are on views it did not
// see. The optimiser is NLopt's BOBYQA (bounded, derivative-free: an image difference has no
// gradient lucent could give).
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "gpu/renderer.h"
#include "model/model.h"
#include "pipeline/thickness_bakes.h"

namespace lucent {

// A scene-linear RGB image: an EXR as lucent's image codec reads it. Refused, naming the file,
// unless it is width x height (checked before its pixels are decoded) and every value finite.
struct LinearImage {
  int width = 0, height = 0;
  std::vector<float> rgb;
};
LinearImage readLinearImage(const std::string& path, int width, int height);

// How far an image is from its reference, over the pixels of a mask, every channel alike:
// `rmse`, and `relative` = rmse / RMS of the reference (the fit's goal is stated in it).
struct ImageError {
  double rmse = 0, relative = 0;
};
ImageError imageError(const std::vector<float>& rgba, const LinearImage& reference, const std::vector<uint8_t>& mask);
ImageError imageError(const LinearImage& image, const LinearImage& reference, const std::vector<uint8_t>& mask);

// The pixels a fit compares: those lucent's image covers, with all eight neighbours, so that
// silhouettes (where the renderers' pixel filters differ) are left out.
std::vector<uint8_t> interiorPixels(const RenderedImage& image);

// One view of a fit manifest (interfaces.md, `lucent fit`): a lucent scene and the reference
// it is compared with; held out views are reported, never fitted to.
struct FitView {
  std::string name;
  bool heldOut = false;
  nlohmann::json scene;
  std::filesystem::path sceneDir;
  std::shared_ptr<const Model> model;
  LinearImage reference;
  std::vector<std::pair<std::string, LinearImage>> compare;  // other renders of the view, by label
};
std::vector<FitView> readFitManifest(const std::string& path);

// The point a fit moves. scale and tint only ever multiply (T3, T4: (x^power scale + ambient)
// t tint), so they are fitted as one colour, `transmission` = scale x tint, and ambient as its
// share of scale; translucency() splits them back, scale the largest channel.
struct FitParameters {
  double power = 4, distortion = 0.2;
  glm::dvec3 transmission{1};
  double ambientShare = 0;
  // The bake: the occlusion law's maxDistance and falloff, or the transmittance law's mean free
  // path (baking.md), whose overall length the fit moves and whose channels keep their ratios.
  double maxDistance = 0.025;  // model units
  std::string falloff = "none";
  std::string law = "occlusion";
  glm::dvec3 meanFreePath{0.001};  // model units
  // T5's wrap in its widest channel; the channels keep the ratios of meanFreePath (the fit
  // scenes': the medium's diffusion lengths), as light carries furthest where it travels furthest.
  double wrap = 0;
  double diffuseScale = 1;  // the medium's diffuse reflectance over its albedo's (shading.md, Inputs)
  bool transmittance() const { return law == "transmittance"; }
  glm::dvec3 wrapColour() const;
  nlohmann::json translucency() const;
};

// A view's scene with `translucency` set into every material override that has a translucency
// object: its keys replace the override's, a thickness bake's members merge into its bake (as a
// preset's do, scene.md). The output is what the fit compares and splits into terms:
// scene-linear EXR, exposure 0, no anti-aliasing, the beauty layer.
nlohmann::json sceneWithTranslucency(const nlohmann::json& scene, const nlohmann::json& translucency);

// How the fit searches: the image is linear in scale x tint and in ambient once power,
// distortion and the bake are fixed (R, T4: radiance = direct + transmission x (back + share x
// ambient term) per channel, summed over the lights; T5's diffusion is part of direct). So
// BOBYQA moves only power, distortion, maxDistance, the wrap and the diffuse scale; at each of its points two renders give every view's
// direct, back and ambient terms (the translucency AOV of a frame at unit scale, and a second frame at unit ambient), and the rest is
// solved there: transmission in closed form (weighted least squares per channel) for each ambient share that a one-dimensional NLopt search
// (Sbplx) tries.
class TranslucencyFit {
 public:
  TranslucencyFit(std::vector<FitView> views, Renderer& renderer);

  // `translucency` applied to view `i` (null: the scene as written).
  RenderedFrame render(size_t i, const nlohmann::json& translucency, const std::vector<Aov>& aovs = {});
  ImageError error(size_t i, const nlohmann::json& translucency);
  // What lucent takes for view `i` (median of three, ms, the renderer warm): with the bake done
  // afresh, or read from memory as a re-render with other parameters of the same bake reads it.
  enum class Bake { Afresh, Kept };
  double viewMs(size_t i, const nlohmann::json& translucency, Bake bake);
  // The same for any scene of a view (its quality settings changed, say): `kept` holds the bake
  // a re-render reads, filled by a first render.
  static double sceneMs(const SceneDescription& scene, const FitView& view, Renderer& renderer, ThicknessBakes& kept, Bake bake);

  struct Result {
    FitParameters best;
    double trainingError = 0;  // RMS over the training views of their relative error
    int evaluations = 0;       // points BOBYQA tried (two renders of the training set each)
  };
  // Fits from the scene's own translucency (the first training view's) for each bake asked for
  // (a falloff of the occlusion law, or "transmittance"), `evaluations` points each, and keeps the best.
  Result fit(const std::vector<std::string>& falloffs, int evaluations);

  const std::vector<FitView>& views() const { return views_; }
  const std::vector<uint8_t>& mask(size_t i) const { return masks_[i]; }

  // A training view: which view, its reference over its mask (RGB, packed), and its weight,
  // 1 / the reference's sum of squares there (a view's squared relative error is its weighted
  // sum of squares).
  struct TrainingView {
    size_t view;
    std::vector<float> reference;
    double weight;
  };
  // A training view's terms at one power, distortion and bake, over its mask, RGB: direct,
  // back (x^power summed over the lights, at unit scale and tint) and the ambient term.
  struct Terms {
    std::vector<float> direct, back, ambient;
  };
  // The linear unknowns solved at one point: the ambient share, its transmission, and the sum
  // over the training views of their squared relative errors there.
  struct LinearPart {
    double share = 0;
    glm::dvec3 transmission{0};
    double sumOfSquares = 0;
  };

 private:
  std::vector<Terms> termsAt(const FitParameters& p);
  LinearPart bestLinearPart(const std::vector<Terms>& terms, double startShare) const;
  double trainingError(const FitParameters& p);

  std::vector<FitView> views_;
  std::vector<std::vector<uint8_t>> masks_;
  std::vector<TrainingView> training_;
  Renderer& renderer_;
  ThicknessBakes bakes_{nullptr};
};

}  // namespace lucent
