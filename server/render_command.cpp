#include "render_command.h"

#include <cstdio>
#include <filesystem>
#include <future>
#include <iostream>
#include <optional>

#include "cache_dir.h"
#include "command_line.h"
#include "core/file_resolver.h"
#include "gltf/gltf_loader.h"
#include "gpu/process_settings.h"
#include "gpu/renderer.h"
#include "image/image_output.h"
#include "model/procedural_mesh.h"
#include "number_text.h"
#include "scene/resolved_scene.h"
#include "scene/scene_description.h"
#include "scene_render.h"
#include "thickness_bakes.h"

namespace lucent {
namespace {

namespace fs = std::filesystem;

struct RenderArgs {
  std::string input, output, cacheDir;
  std::optional<int> width, height;
  bool verbose = false, help = false;
};

RenderArgs parseRenderArgs(const std::vector<std::string>& args) {
  RenderArgs r;
  for (ArgumentCursor c(args); c.next();) {
    const std::string& a = c.argument();
    if (a == "-o" || a == "--output")
      r.output = c.value();
    else if (a == "--width")
      r.width = static_cast<int>(parseInteger(a, c.value(), 1, 8192));
    else if (a == "--height")
      r.height = static_cast<int>(parseInteger(a, c.value(), 1, 8192));
    else if (a == "--cache-dir")
      r.cacheDir = c.value();
    else if (a == "-v" || a == "--verbose")
      r.verbose = true;
    else
      takeCommonArgument(a, r.input, r.help, "one input file is allowed");
  }
  return r;
}

bool isModelFile(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  return ext == ".glb" || ext == ".gltf" || ext == ".GLB" || ext == ".GLTF";
}

void printStats(const RenderStats& s, double loadMs, double encodeMs) {
  std::fprintf(stderr,
               "lucent: debug: load %.2f ms, upload %.2f ms, gbuffer %.2f ms, lighting %.2f ms, post %.2f ms, "
               "readback %.2f ms, encode %.2f ms; lights %u, tiles shaded %u, tiles with translucency %u, "
               "light-tile pairs after culling %u, translucency path %s, gpu scene %s\n",
               loadMs, s.uploadMs, s.gbufferMs, s.lightingMs, s.postMs, s.readbackMs, encodeMs, s.lights, s.tilesShaded, s.tilesTranslucent,
               s.lightTilePairs, s.translucencyPath ? "on" : "off", s.gpuSceneReused ? "reused" : "uploaded");
}

void printBakes(const BakedScene& b) {
  std::fprintf(stderr, "lucent: debug: bake %.2f ms, %zu materials needed a bake", b.ms, b.needed);
  for (const MaterialBake& m : b.bakes)
    std::fprintf(stderr, "; '%s' %s %s", m.name.c_str(), bake::modeName(m.result.mode), m.cacheHit ? "from the cache" : "baked");
  std::fprintf(stderr, "\n");
}

// Sets the command's process settings (before any thread starts) and returns the options of
// its renderer.
RendererOptions setUpForRendering(const std::string& cacheDirFlag) {
  useMesaShaderCache(cacheDirectory(cacheDirFlag) + "/mesa");
  RendererOptions o;
  o.vulkan.validation = validationFromEnvironment();
  return o;
}

// Scene, model and their files, as the command line finds them.
struct LoadedRequest {
  SceneDescription scene;
  std::shared_ptr<const Model> model;
  std::unique_ptr<FileResolver> sceneFiles;
};

LoadedRequest loadRequest(const RenderArgs& args, Warnings& warnings) {
  LoadedRequest req;
  std::string modelPath;
  if (isModelFile(args.input)) {
    req.scene = thumbnailScene(fs::path(args.input).filename().string(), args.width.value_or(512), args.height.value_or(512));
    modelPath = args.input;
    req.sceneFiles = std::make_unique<DirectoryResolver>(fs::path(args.input).parent_path().string());
  } else {
    const std::vector<uint8_t> text = readFile(args.input);
    try {
      req.scene = parseScene(std::string(text.begin(), text.end()));
    } catch (InputError& e) {
      std::vector<Problem> problems = e.problems();
      for (Problem& p : problems) p.pointer = args.input + ": " + (p.pointer.empty() ? "/" : p.pointer);
      throw InputError(problems, e.kind());
    }
    if (args.width) req.scene.output.width = *args.width;
    if (args.height) req.scene.output.height = *args.height;
    checkOutput(req.scene.output);  // the size rules again, after the overrides
    // The scene is the user's own file: its model may sit anywhere relative to it.
    const fs::path sceneDir = fs::path(args.input).parent_path();
    modelPath = (sceneDir / req.scene.modelUri).string();
    req.sceneFiles = std::make_unique<DirectoryResolver>(sceneDir.string());
  }
  // The glTF's own files must stay in its directory: a model is not trusted to name paths.
  DirectoryResolver modelFiles(fs::path(modelPath).parent_path().string());
  req.model = loadModel(readFile(modelPath), modelPath, modelFiles, warnings);
  return req;
}

const char* kRenderHelp =
    "usage: lucent render SCENE.json -o OUT [--width N --height N] [--cache-dir DIR] [-v]\n"
    "       lucent render MODEL.glb|MODEL.gltf -o OUT [--width N --height N]\n"
    "Renders a scene (docs/scene.md) or a model as a thumbnail with every default.\n"
    "The format is output.format, else OUT's extension (.png .jpg .jpeg .webp .exr), else png.\n"
    "  -v, --verbose   print stage timings and what the frame skipped\n";

}  // namespace

int renderCommand(const std::vector<std::string>& argv) {
  const RenderArgs args = parseRenderArgs(argv);
  if (answerHelpOrRequire({"render", "an input file", "OUT"}, args.help, args.input, args.output, kRenderHelp)) return 0;
  const auto start = std::chrono::steady_clock::now();
  // The Vulkan device (the loader, lavapipe and LLVM: ~100 ms) starts while the model loads.
  // setUpForRendering sets the process's environment, so it runs before that thread exists.
  std::future<std::unique_ptr<Renderer>> startingRenderer =
      std::async(std::launch::async, [options = setUpForRendering(args.cacheDir)] { return std::make_unique<Renderer>(options); });
  Warnings warnings;
  LoadedRequest req = loadRequest(args, warnings);
  if (!req.scene.output.format) {
    const auto fromExtension = formatFromExtension(args.output);
    req.scene.output.format = fromExtension.value_or(ImageFormat::Png);
  }
  checkOutput(req.scene.output);
  printWarnings(warnings);

  const double loadMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  const std::unique_ptr<Renderer> renderer = startingRenderer.get();
  ThicknessBakes bakes(std::make_shared<bake::BakeCache>(cacheDirectory(args.cacheDir) + "/bake"));
  const SceneRender rendered = renderScene(req.scene, req.model, bakes, *renderer, *req.sceneFiles);
  const auto encodeStart = std::chrono::steady_clock::now();
  writeImage(rendered.frame, req.scene.output, args.output);
  const double encodeMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - encodeStart).count();
  if (args.verbose || std::getenv("LUCENT_DEBUG")) {
    printStats(rendered.frame.stats, loadMs + rendered.resolveMs, encodeMs);
    printBakes(rendered.baked);
  }
  if (renderer->vulkan().validationMessageCount() > 0) {
    for (const std::string& m : renderer->vulkan().validationMessages()) std::cerr << "lucent: vulkan validation: " << m << "\n";
    return 1;
  }
  std::cout << args.output << "\n";
  return 0;
}

int validateCommand(const std::vector<std::string>& argv) {
  RenderArgs args = parseRenderArgs(argv);
  if (args.help || args.input.empty()) {
    std::cout << "usage: lucent validate SCENE.json\nChecks a scene against the schema and its model; prints every problem.\n";
    return args.help ? 0 : 2;
  }
  Warnings warnings;
  LoadedRequest req = loadRequest(args, warnings);
  if (req.scene.output.format) checkOutput(req.scene.output);
  resolveScene(req.scene, *req.model);
  printWarnings(warnings);
  std::cout << args.input << ": valid\n";
  return 0;
}

int demoCommand(const std::vector<std::string>& argv) {
  RenderArgs args = parseRenderArgs(argv);
  if (args.help) {
    std::cout << "usage: lucent demo [-o OUT.png]\nRenders the built-in demo: a translucent torus lit from behind.\n";
    return 0;
  }
  const std::string out = args.output.empty() ? "lucent-demo.png" : args.output;
  auto model = demoModel();
  SceneDescription scene = parseScene(std::string(R"({
    "model": {"uri": "demo"},
    "camera": {"frame": {"azimuth": 20, "elevation": 35}},
    "materials": [{"match": "*", "translucency": {"power": 3, "distortion": 0.25, "ambient": 0.05, "scale": 2.0,
                   "tint": [1.0, 0.45, 0.3]}}],
    "output": {"width": 768, "height": 512}
  })"));
  scene.output.format = formatFromExtension(out).value_or(ImageFormat::Png);
  // The torus carries _THICKNESS, so its translucency takes the thickness from the vertices.
  const ResolvedScene resolved = resolveScene(scene, *model);
  Renderer renderer(setUpForRendering(args.cacheDir));
  DirectoryResolver none("");
  const RenderedFrame image = renderer.render(model, resolved, none);
  writeImage(image, scene.output, out);
  if (args.verbose) printStats(image.stats, 0, 0);
  std::cout << "lucent demo: wrote " << fs::absolute(out).string() << "\n";
  return 0;
}

}  // namespace lucent
