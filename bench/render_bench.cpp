// A plain harness that prints a table: a 512x512 thumbnail of StanfordBunny-144k with three
// lights and translucency from a constant. Cold: a fresh `lucent render` process (Mesa's
// shader cache warm after the first). Warm: one process, the model already resident; each
// warm frame is followed by the same frame without an environment ("environment": null), so
// that the cost of image-based lighting is read side by side; then the default thumbnail (the
// README's rig, no scene) with and without shadows, and the scene with and without
// translucency's wrap, with and without a dielectric other than glTF's core one (the specular
// layer, shading.md F1), and with and without a clear coat (C0-C4), frame after frame, for
// their cost.
//   build/bench/render_bench [runs]
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <string>
#include <vector>

#include "core/file_resolver.h"
#include "gltf/gltf_loader.h"
#include "gpu/process_settings.h"
#include "gpu/renderer.h"
#include "image/image_output.h"
#include "scene/resolved_scene.h"

namespace {

using Clock = std::chrono::steady_clock;
double ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

const std::string kModel = std::string(LUCENT_ASSETS_DIR) + "/StanfordBunny-144k/bunny-144k.glb";

std::string sceneJson() {
  return R"({"model": {"uri": ")" + kModel + R"("},
    "lights": [{"type": "directional", "direction": [-0.4, -0.6, -0.7], "intensity": 2.5},
               {"type": "point", "position": [1, 0.5, 1], "intensity": 5},
               {"type": "directional", "direction": [0.1, -0.2, 1], "intensity": 3}],
    "materials": [{"match": "*", "translucency": {"power": 4, "distortion": 0.2, "thickness": {"value": 0.6}}}],
    "output": {"width": 512, "height": 512, "format": "png"}})";
}

// Two scenes' frames, alternating so that both see the same machine: each one's total per image
// (render and encode) and lighting pass, medians over `runs` (the first pair, pipelines' first
// use, left out), and the stage `stageMs` reads.
struct Pair {
  double total[2], lighting[2], stage[2];
};
template <class Stage>
Pair pairedFrames(lucent::Renderer& renderer, const std::shared_ptr<const lucent::Model>& model, const lucent::ResolvedScene (&scenes)[2],
                  const lucent::OutputDescription& output, const lucent::FileResolver& files, int runs, Stage stageMs) {
  std::vector<double> total[2], lighting[2], stage[2];
  for (int i = 0; i < runs + 1; ++i)
    for (int k = 0; k < 2; ++k) {
      const auto a = Clock::now();
      const lucent::RenderedFrame img = renderer.render(model, scenes[k], files);
      lucent::encodeImage(img, output.encoding());
      if (i == 0) continue;
      total[k].push_back(ms(a, Clock::now()));
      lighting[k].push_back(img.stats.lightingMs);
      stage[k].push_back(stageMs(img.stats));
    }
  return {{median(total[0]), median(total[1])}, {median(lighting[0]), median(lighting[1])}, {median(stage[0]), median(stage[1])}};
}

// A feature's pair of pairedFrames (with it, then without, `stage` the G-buffer): both stages,
// both lighting passes, and the cost per image.
void printFeaturePair(const char* title, const char* with, const char* without, const Pair& pair) {
  std::printf("\n%s\n", title);
  std::printf("warm, %-38s %10.2f\n", (std::string(with) + ": G-buffer").c_str(), pair.stage[0]);
  std::printf("warm, %-38s %10.2f\n", (std::string(without) + ": G-buffer").c_str(), pair.stage[1]);
  std::printf("warm, %-38s %10.2f\n", (std::string(with) + ": lighting").c_str(), pair.lighting[0]);
  std::printf("warm, %-38s %10.2f\n", (std::string(without) + ": lighting").c_str(), pair.lighting[1]);
  std::printf("%-44s %10.2f\n", (std::string(with) + "'s cost per image, median ratio").c_str(), pair.total[0] / pair.total[1]);
}

double coldProcessMs(const std::string& scenePath, const std::string& out) {
  const auto t0 = Clock::now();
  const std::string cmd = std::string(LUCENT_BINARY) + " render " + scenePath + " -o " + out + " > /dev/null";
  if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "lucent render failed\n");
  return ms(t0, Clock::now());
}

}  // namespace

int main(int argc, char** argv) {
  using namespace lucent;
  const int runs = argc > 1 ? std::max(3, std::atoi(argv[1])) : 20;
  const auto dir = std::filesystem::temp_directory_path() / "lucent-bench";
  std::filesystem::create_directories(dir);
  // The process settings `lucent` sets in its main(), so that warm frames are measured alike.
  keepFreedFrameMemory();
  useMesaShaderCache((dir / "mesa").string());
  const std::string scenePath = (dir / "scene.json").string();
  std::ofstream(scenePath) << sceneJson();

  // Cold process: the first run may fill Mesa's shader cache; report both. Beside it, a
  // process that only starts (`lucent --version`): the dynamic loading of the libraries.
  std::vector<double> cold, start;
  for (int i = 0; i < 4; ++i) cold.push_back(coldProcessMs(scenePath, (dir / "cold.png").string()));
  for (int i = 0; i < 3; ++i) {
    const auto s0 = Clock::now();
    if (std::system((std::string(LUCENT_BINARY) + " --version > /dev/null").c_str()) != 0)
      std::fprintf(stderr, "lucent --version failed\n");
    start.push_back(ms(s0, Clock::now()));
  }

  // Warm, in one process.
  RendererOptions options;
  options.reuseFrames = false;  // every pass of every frame timed: no frame re-shades the one before
  const auto t0 = Clock::now();
  Renderer renderer(options);
  const auto t1 = Clock::now();
  Warnings warnings;
  DirectoryResolver files(std::filesystem::path(kModel).parent_path().string());
  const auto t2 = Clock::now();
  auto model = loadModel(readFile(kModel), kModel, files, warnings);
  const SceneDescription scene = parseScene(sceneJson());
  const ResolvedScene resolved = resolveScene(scene, *model);
  const double loadMs = ms(t2, Clock::now());
  SceneDescription bare = scene;
  bare.environment.reset();
  ResolvedScene withoutEnvironment = resolveScene(bare, *model);
  withoutEnvironment.lights = resolved.lights;  // the same three lights: only the environment differs

  std::vector<double> total, upload, shadow, gbuffer, lighting, post, readback, encode, bareLighting, bareTotal;
  double firstUpload = 0;
  for (int i = 0; i < runs + 1; ++i) {
    const auto a = Clock::now();
    const RenderedFrame img = renderer.render(model, resolved, files);
    const auto b = Clock::now();
    const std::vector<uint8_t> png = encodeImage(img, scene.output.encoding());
    const auto c = Clock::now();
    if (i == 0) {
      firstUpload = img.stats.uploadMs;
      continue;  // first frame: pipeline compilation and geometry upload
    }
    total.push_back(ms(a, c));
    upload.push_back(img.stats.uploadMs);
    shadow.push_back(img.stats.shadowMs);
    gbuffer.push_back(img.stats.gbufferMs);
    lighting.push_back(img.stats.lightingMs);
    post.push_back(img.stats.postMs);
    readback.push_back(img.stats.readbackMs);
    encode.push_back(ms(b, c));
    const auto d = Clock::now();
    const RenderedFrame bareImg = renderer.render(model, withoutEnvironment, files);
    encodeImage(bareImg, scene.output.encoding());
    bareTotal.push_back(ms(d, Clock::now()));
    bareLighting.push_back(bareImg.stats.lightingMs);
  }

  // The default thumbnail, shadows on and off.
  SceneDescription thumbnail = parseScene(R"({"model": {"uri": ")" + kModel + R"("}})");
  SceneDescription unshadowed = thumbnail;
  unshadowed.shadows.enabled = false;
  const ResolvedScene rigs[2] = {resolveScene(thumbnail, *model), resolveScene(unshadowed, *model)};
  const Pair shadows = pairedFrames(renderer, model, rigs, thumbnail.output, files, runs, [](const RenderStats& s) { return s.shadowMs; });
  // The benchmark's scene with and without translucency's wrap (shading.md T5).
  SceneDescription wrapped = scene;
  (*wrapped.materials[0].translucency)->wrap = glm::dvec3(0.1, 0.06, 0.03);
  const ResolvedScene wraps[2] = {resolveScene(wrapped, *model), resolved};
  const Pair wrap = pairedFrames(renderer, model, wraps, scene.output, files, runs, [](const RenderStats& s) { return s.lightingMs; });
  // The benchmark's scene with a change to its material and without, the G-buffer the stage timed.
  auto materialPair = [&](auto change) {
    SceneDescription changed = scene;
    change(changed.materials[0]);
    const ResolvedScene pair[2] = {resolveScene(changed, *model), resolved};
    return pairedFrames(renderer, model, pair, scene.output, files, runs, [](const RenderStats& s) { return s.gbufferMs; });
  };
  // A sapphire's index and a coloured specular (F1); a clear coat; a sheen; a thin film; anisotropy.
  const Pair layer = materialPair([](MaterialOverride& m) {
    m.ior = 1.76;
    m.specularColorFactor = glm::dvec3(1, 0.8, 0.6);
  });
  const Pair coat = materialPair([](MaterialOverride& m) {
    m.clearcoatFactor = 1;
    m.clearcoatRoughnessFactor = 0.1;
  });
  const Pair sheen = materialPair([](MaterialOverride& m) {
    m.sheenColorFactor = glm::dvec3(1, 0.9, 0.8);
    m.sheenRoughnessFactor = 0.4;
  });
  const Pair film = materialPair([](MaterialOverride& m) {
    m.iridescenceFactor = 1;
    m.iridescenceThicknessMaximum = 450;
  });
  const Pair anisotropy = materialPair([](MaterialOverride& m) { m.anisotropyStrength = 0.8; });

  const std::filesystem::path modelPath(kModel);
  const std::string modelName = (modelPath.parent_path().filename() / modelPath.filename()).string();  // not the machine's checkout
  std::printf("lucent render benchmark: %s, %zu triangles, 512x512, 3 lights, constant thickness, fxaa, png\n", modelName.c_str(),
              model->triangleCount());
  std::printf("device: %s\n\n", renderer.deviceName().c_str());
  std::printf("%-44s %10s\n", "stage", "ms");
  std::printf("%-44s %10.1f\n", "cold process, first run (shader cache cold?)", cold[0]);
  std::printf("%-44s %10.1f\n", "cold process, median of next 3 (cache warm)", median({cold.begin() + 1, cold.end()}));
  std::printf("%-44s %10.1f\n", "  of which process start (lucent --version)", median(start));
  std::printf("%-44s %10.1f\n", "Vulkan instance + device + pipelines", ms(t0, t1));
  std::printf("%-44s %10.1f\n", "load (parse glTF, flatten, resolve)", loadMs);
  std::printf("%-44s %10.1f\n", "upload, first frame (geometry)", firstUpload);
  std::printf("%-44s %10.2f\n", "warm: upload (material + light tables)", median(upload));
  std::printf("%-44s %10.2f\n", "warm: shadow maps (3 lights)", median(shadow));
  std::printf("%-44s %10.2f\n", "warm: G-buffer", median(gbuffer));
  std::printf("%-44s %10.2f\n", "warm: lighting (tiles, 4 terms, tone map)", median(lighting));
  std::printf("%-44s %10.2f\n", "warm: post (SSAA resolve / FXAA)", median(post));
  std::printf("%-44s %10.2f\n", "warm: read-back", median(readback));
  std::printf("%-44s %10.2f\n", "warm: PNG encode", median(encode));
  std::printf("%-44s %10.2f\n", "warm: total per image (median)", median(total));
  std::printf("%-44s %10.2f\n", "warm, no environment: lighting", median(bareLighting));
  std::printf("%-44s %10.2f\n", "warm, no environment: total per image", median(bareTotal));
  std::printf("\ndefault thumbnail (the rig: 2 directional lights with the studio environment), 512x512 png\n");
  std::printf("%-44s %10.2f\n", "warm, shadows: shadow maps", shadows.stage[0]);
  std::printf("%-44s %10.2f\n", "warm, shadows: lighting", shadows.lighting[0]);
  std::printf("%-44s %10.2f\n", "warm, shadows: total per image", shadows.total[0]);
  std::printf("%-44s %10.2f\n", "warm, no shadows: lighting", shadows.lighting[1]);
  std::printf("%-44s %10.2f\n", "warm, no shadows: total per image", shadows.total[1]);
  std::printf("%-44s %10.2f\n", "shadows' cost, median ratio", shadows.total[0] / shadows.total[1]);
  std::printf("\nthe benchmark's scene with translucency's wrap (T5) [0.1, 0.06, 0.03] and without\n");
  std::printf("%-44s %10.2f\n", "warm, wrap: lighting", wrap.lighting[0]);
  std::printf("%-44s %10.2f\n", "warm, no wrap: lighting", wrap.lighting[1]);
  std::printf("%-44s %10.2f\n", "wrap's cost in lighting, median ratio", wrap.lighting[0] / wrap.lighting[1]);
  std::printf("%-44s %10.2f\n", "wrap's cost per image, median ratio", wrap.total[0] / wrap.total[1]);
  printFeaturePair("the benchmark's scene with ior 1.76 and specularColorFactor [1, 0.8, 0.6] (F1, the specular layer) and without",
                   "specular layer", "core dielectric", layer);
  printFeaturePair("the benchmark's scene under a clear coat (C0-C4: factor 1, roughness 0.1) and without", "clear coat", "no coat", coat);
  printFeaturePair("the benchmark's scene under a sheen (H0-H5: colour [1, 0.9, 0.8], roughness 0.4) and without", "sheen", "no sheen",
                   sheen);
  printFeaturePair("the benchmark's scene under a thin film (K0-K3: factor 1, 450 nm) and without", "film", "no film", film);
  printFeaturePair(
      "the benchmark's scene with anisotropy (N0: strength 0.8; the bunny has no UV or tangents, so the cost of its layer and its frame, "
      "not of the lobe) and without",
      "anisotropy", "isotropic", anisotropy);
  std::printf("\n(%d warm runs; medians)\n", runs);
  return 0;
}
