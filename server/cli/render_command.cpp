#include "cli/render_command.h"

#include <cmath>
#include <filesystem>
#include <functional>
#include <future>
#include <iostream>
#include <map>
#include <optional>

#include "cli/batch_render.h"
#include "cli/cache_dir.h"
#include "cli/command_line.h"
#include "core/bounded_json.h"
#include "core/file_resolver.h"
#include "gpu/process_settings.h"
#include "gpu/renderer.h"
#include "model/procedural_mesh.h"
#include "pipeline/render_request.h"
#include "pipeline/thickness_bakes.h"
#include "pipeline/turntable.h"
#include "scene/resolved_scene.h"
#include "scene/scene_description.h"

namespace lucent {
namespace {

namespace fs = std::filesystem;

struct RenderArgs {
  std::vector<std::string> inputs;
  std::string output, outDir, manifest, cacheDir;
  std::string shard;      // --shard I/N
  std::string bakeRedis;  // --bake-redis HOST:PORT
  SceneOverrides overrides;
  std::optional<ImageFormat> format;
  int views = 1;                      // --views N: a turntable of N images an input
  ViewsAs viewsAs = ViewsAs::Images;  // --views-as
  bool verbose = false, quiet = false;
  DeviceChoice device = DeviceChoice::Cpu;
};

// The flags that set a scene key (docs/scene.md), each the key it names: the schema checks the
// value as it checks the key's.
struct SceneFlag {
  const char* flag;
  const char* key;  // JSON pointer into the scene
  const char* help;
  bool integer = false;  // the schema's type at `key` is integer: the flag says INT and refuses 300.5 by its own name
};
constexpr SceneFlag kNumberFlags[] = {
    {"--width", "/output/width", "output width in pixels", true},
    {"--height", "/output/height", "output height in pixels", true},
    {"--azimuth", "/camera/frame/azimuth", "framing camera: degrees around the model"},
    {"--elevation", "/camera/frame/elevation", "framing camera: degrees above the horizon"},
    {"--fov", "/camera/frame/yfov", "framing camera: vertical field of view, degrees"},
    {"--gltf-camera", "/camera/gltfCamera", "the glTF's camera of that index, at its node, in place of the framing", true},
    {"--exposure", "/output/exposure", "EV: radiance times 2^EV"},
    {"--quality", "/output/quality", "JPEG and WebP quality, 1..100", true},
    {"--shadow-resolution", "/shadows/resolution", "texels on a side of each shadow map, 128..4096", true},
    {"--time", "/model/animation/time", "seconds into the animation (--animation; the first one without it)"},
    {"--metres-per-unit", "/model/metresPerUnit",
     "the model's unit in metres, e.g. 0.01 for centimetres: the scale a preset's lengths are read at"},
};

// An integer flag's value: a whole number, said so when it is not.
CLI::Validator wholeNumber() {
  return CLI::Validator(
      [](const std::string& text) {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        return end != text.c_str() && *end == '\0' && v == std::floor(v) ? std::string() : "expects a whole number, got '" + text + "'";
      },
      "");
}
constexpr SceneFlag kWordFlags[] = {
    {"--antialias", "/output/antialias", "none, fxaa or ssaa4"},
    {"--tonemap", "/output/tonemap", "khr-pbr-neutral, aces or none"},
    {"--variant", "/model/variant", "a KHR_materials_variants variant by name (lucent validate lists the model's)"},
    {"--animation", "/model/animation/clip",
     "the glTF animation to pose the model in, by name or index (lucent validate lists the model's)"},
};
constexpr SceneFlag kBackgroundFlag = {"--background", "/output/background", "R,G,B[,A], linear (alpha 1 if absent)"};

// A whole number as a JSON integer (the schema's integer keys), any other as a number.
nlohmann::json jsonNumber(double v) {
  return v == std::floor(v) && std::fabs(v) < 9e15 ? nlohmann::json(static_cast<int64_t>(v)) : nlohmann::json(v);
}

// Declares the scene flags on `app`; the returned function, called after parsing, sets those
// given into `overrides`.
std::function<void()> addSceneFlags(CLI::App& app, SceneOverrides& overrides) {
  auto numbers = std::make_shared<std::map<std::string, double>>();
  auto words = std::make_shared<std::map<std::string, std::string>>();
  auto background = std::make_shared<std::vector<double>>();
  std::vector<std::pair<CLI::Option*, std::function<void()>>> given;
  for (const SceneFlag& f : kNumberFlags) {
    CLI::Option* o = app.add_option(f.flag, (*numbers)[f.flag], std::string(f.help) + " (" + f.key + ")")->group("Scene");
    if (f.integer) o->check(wholeNumber())->type_name("INT");
    given.emplace_back(o, [&overrides, numbers, f] { overrides.set(f.flag, f.key, jsonNumber(numbers->at(f.flag))); });
  }
  for (const SceneFlag& f : kWordFlags) {
    CLI::Option* o = app.add_option(f.flag, (*words)[f.flag], std::string(f.help) + " (" + f.key + ")")->group("Scene");
    given.emplace_back(o, [&overrides, words, f] { overrides.set(f.flag, f.key, words->at(f.flag)); });
  }
  auto shadows = std::make_shared<std::string>();
  CLI::Option* shadowSwitch =
      app.add_option("--shadows", *shadows, "on (the default) or off: whether lights cast shadows (/shadows/enabled)")
          ->check(CLI::IsMember({"on", "off"}))
          ->group("Scene");
  given.emplace_back(shadowSwitch, [&overrides, shadows] { overrides.set("--shadows", "/shadows/enabled", *shadows == "on"); });
  auto environment = std::make_shared<std::string>();
  CLI::Option* env =
      app.add_option("--environment", *environment, "studio (the default), none, or an equirectangular .hdr or .exr file (/environment)")
          ->group("Scene");
  given.emplace_back(env, [&overrides, environment] { overrides.setEnvironment("--environment", *environment); });
  CLI::Option* bg = app.add_option(kBackgroundFlag.flag, *background, std::string(kBackgroundFlag.help) + " (" + kBackgroundFlag.key + ")")
                        ->delimiter(',')
                        ->expected(3, 4)
                        ->group("Scene");
  given.emplace_back(bg, [&overrides, background] {
    std::vector<double> rgba = *background;
    if (rgba.size() == 3) rgba.push_back(1);
    overrides.set(kBackgroundFlag.flag, kBackgroundFlag.key, rgba);
  });
  return [given] {
    for (const auto& [option, set] : given)
      if (option->count()) set();
  };
}

void addCacheAndVerbosity(CLI::App& app, RenderArgs& r) {
  app.add_option("--cache-dir", r.cacheDir, "the bake and shader caches (default: $LUCENT_CACHE_DIR, else ~/.cache/lucent)");
  app.add_flag("-v,--verbose", r.verbose, "print stage timings and what the frame skipped");
  app.add_flag("-q,--quiet", r.quiet, "no progress (a bake's bar or line, a batch's progress line)");
  addDeviceOption(app, r.device);
}

void addFormat(CLI::App& app, std::string& format) {
  app.add_option("--format", format, "png, jpeg, webp or exr: names the files of --out-dir; with -o, must agree with OUT")
      ->check(CLI::IsMember({"png", "jpeg", "webp", "exr"}));
}

// `lucent render`'s arguments, or nullopt when --help was answered.
std::optional<RenderArgs> parseRenderArgs(const std::vector<std::string>& args) {
  CLI::App app(
      "Renders a scene (docs/scene.md), or a model as a thumbnail with every default. Many inputs render in one process, each to "
      "DIR/<input's name>.<format>; a manifest has one render a line, {\"output\": \"NAME.png\", \"scene\": {...}}, its models relative "
      "to the manifest. A render that fails is reported and the rest go on; the exit status is 0 only when every image was written. "
      "OUT's extension (.png .jpg .jpeg .webp .exr) is the format; in DIR the name follows --format, else output.format, else png. "
      "The Scene flags set their keys in every scene rendered.",
      "render");
  app.footer(
      "Forms:\n  lucent render SCENE.json|MODEL.glb -o OUT [options]\n  lucent render INPUT... --out-dir DIR [options]\n"
      "  lucent render --manifest SWEEP.jsonl --out-dir DIR [options]");
  RenderArgs r;
  std::string format;
  app.add_option("inputs", r.inputs, "scene files (.json) or models (.glb, .gltf)");
  app.add_option("-o,--output", r.output, "the image of a single input");
  app.add_option("--out-dir", r.outDir, "where the images of many inputs, or of a manifest, go");
  app.add_option("--manifest", r.manifest, "a JSONL sweep, one render a line");
  app.add_option("--views", r.views,
                 "a turntable: N views of each render, the framing camera turned 360/N degrees about +Y between them from its "
                 "azimuth at one distance (camera.frame.turntable), written as --views-as says (the model, its bake and its GPU "
                 "copy are reused)")
      ->check(CLI::Range(1, 360));
  app.add_option("--views-as", r.viewsAs,
                 "how --views are written: images (OUT-0, OUT-1, ...), animation (one animated WebP, OUT itself, each view 100 ms, "
                 "looping) or sheet (one contact sheet, OUT itself: ceil(sqrt(N)) views a row); default images")
      ->transform(CLI::CheckedTransformer(kViewsAsNames, CLI::ignore_case));
  app.add_option("--bake-redis", r.bakeRedis,
                 "HOST:PORT of a Redis holding a bake cache shared with other tasks and hosts (after the disk cache; best effort)");
  app.add_option("--shard", r.shard,
                 "I/N: render only the manifest's lines whose index (0-based, blank lines not counted) is I modulo N, so that N "
                 "tasks render every line once; default: Slurm's SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN / "
                 "SLURM_ARRAY_TASK_COUNT in a job array, else 0/1");
  addFormat(app, format);
  const std::function<void()> setSceneFlags = addSceneFlags(app, r.overrides);
  addCacheAndVerbosity(app, r);
  if (parseArguments(app, args)) return std::nullopt;
  if (!format.empty()) r.format = formatFromExtension("." + format);
  setSceneFlags();
  return r;
}

// Sets the command's process settings (before any thread starts) and returns the options of
// its renderer.
RendererOptions setUpForRendering(const RenderArgs& args) {
  useMesaShaderCache(cacheDirectory(args.cacheDir) + "/mesa");
  RendererOptions o;
  o.vulkan.validation = validationFromEnvironment();
  o.vulkan.device = args.device;
  return o;
}

BatchJob jobOfInput(const std::string& input, JobOutput output, const RenderArgs& args) {
  return {input, std::move(output), args.format,
          [input, overrides = args.overrides](ModelFiles& m, Warnings& w, const OutputSettler& settle) {
            return loadRequest(input, overrides, m, w, settle);
          }};
}

// One job per input, each written to DIR/<input's stem>.<format>; two inputs with one stem are
// refused before anything is rendered rather than one image overwriting the other.
std::vector<BatchJob> jobsOfInputs(const RenderArgs& args) {
  std::vector<BatchJob> jobs;
  std::map<std::string, std::string> inputOf;
  for (const std::string& input : args.inputs) {
    const std::string stem = (fs::path(args.outDir) / fs::path(input).stem()).string();
    if (auto [at, fresh] = inputOf.emplace(stem, input); !fresh)
      throw InputError(input, "would write " + stem + ".*, as " + at->second + " does: rename one, or render them apart");
    jobs.push_back(jobOfInput(input, {stem, true}, args));
  }
  return jobs;
}

// A manifest's line: {"output": "NAME.png", "scene": {...}}. The scene is parsed and its output
// settled here, so that a line that cannot render stops the sweep before it starts; its model,
// relative to the manifest (or absolute), is read when the job runs.
BatchJob jobOfManifestLine(const std::string& line, const std::string& label, const RenderArgs& args) {
  const ManifestLine entry = readManifestLine(line, label);
  SceneDescription scene = args.overrides.parse(entry.scene, label);
  BatchJob job{label, {(fs::path(args.outDir) / entry.output).string()}, args.format, {}};
  OutputDescription settled = scene.output;
  settleJobOutput(job, settled, label + ": /output");
  job.load = [scene = std::move(scene), base = fs::path(args.manifest).parent_path(), overrides = args.overrides](
                 ModelFiles& m, Warnings& w, const OutputSettler& settle) { return loadScene(scene, base, overrides, m, w, settle); };
  return job;
}

// The task's share of the manifest's lines, each a job (jobOfManifestLine); a shard beyond the
// manifest's lines has none: it succeeds with nothing to do.
std::vector<BatchJob> jobsOfManifest(const RenderArgs& args, const Shard& shard) {
  std::vector<BatchJob> jobs;
  readManifest(args.manifest, shard, [&](const std::string& line, const std::string& label, bool mine) {
    BatchJob job = jobOfManifestLine(line, label, args);
    std::string output = job.output.path;
    if (mine) jobs.push_back(std::move(job));
    return output;
  });
  return jobs;
}

// A job whose file -o names, its name checked (against --format) before anything is read.
BatchJob namedByOption(BatchJob job) {
  OutputDescription asked;
  settleJobOutput(job, asked, "-o");
  return job;
}

// The renders of a command, and, for a manifest, the share of it they are.
struct CommandJobs {
  std::vector<BatchJob> jobs;
  std::optional<Shard> shard;
};

CommandJobs jobsOf(const RenderArgs& args) {
  if (!args.manifest.empty()) {
    if (!args.inputs.empty()) throw InputError(args.inputs.front(), "unexpected argument (--manifest names the renders)");
    if (args.outDir.empty()) throw InputError("--manifest", "needs --out-dir DIR");
    const Shard shard = shardOf(args.shard, [](const char* name) { return std::getenv(name); });
    return {jobsOfManifest(args, shard), shard};
  }
  if (!args.shard.empty()) throw InputError("--shard", "shares out a manifest's lines: it needs --manifest");
  if (args.inputs.empty()) throw InputError("render", "needs an input file (lucent render --help)");
  if (!args.outDir.empty()) {
    if (!args.output.empty()) throw InputError("-o", "names one image; --out-dir takes the images of many");
    return {jobsOfInputs(args)};
  }
  if (args.inputs.size() > 1) throw InputError(args.inputs[1], "unexpected argument (several inputs need --out-dir DIR)");
  if (args.output.empty()) throw InputError("render", "needs -o OUT (or --out-dir DIR)");
  // One named file goes into a folder that is there: a typo in it is an error, not a new folder
  // (--out-dir and a manifest's subfolders are made).
  const fs::path folder = fs::path(args.output).parent_path();
  if (!folder.empty() && !fs::is_directory(folder)) throw InputError("-o", "the folder '" + folder.string() + "' does not exist");
  return {{namedByOption(jobOfInput(args.inputs.front(), {args.output}, args))}};
}

// The directories the jobs write into (a manifest's outputs may name subdirectories).
void createOutputDirectories(const std::vector<BatchJob>& jobs) {
  for (const BatchJob& job : jobs) {
    const fs::path dir = fs::path(job.output.path).parent_path();
    if (!dir.empty()) fs::create_directories(dir);
  }
}

// The file view i of a turntable's images goes to: NAME-i (before the extension of a named file).
std::string viewOutputPath(const JobOutput& output, int i) {
  const fs::path path(output.path);
  const std::string suffix = "-" + std::to_string(i);
  return output.stemOnly ? output.path + suffix
                         : (path.parent_path() / (path.stem().string() + suffix + path.extension().string())).string();
}

// A turntable (--views N, turntable.h): each job as N, the i-th turned by 360 i / N degrees,
// written as NAME-i, or kept for the one file (an animated WebP, a sheet) its last view writes.
// The jobs of one input share its model, bake and GPU copy (ModelFiles, the bake cache, the renderer).
std::vector<BatchJob> turntableJobs(const std::vector<BatchJob>& jobs, int views, ViewsAs as) {
  if (views == 1 && as == ViewsAs::Images) return jobs;
  std::vector<BatchJob> turned;
  for (const BatchJob& job : jobs) {
    const auto assembly = as == ViewsAs::Images ? nullptr : std::make_shared<ViewAssembly>(as, views);
    for (int i = 0; i < views; ++i) {
      BatchJob view = job;
      if (as == ViewsAs::Images) view.output.path = viewOutputPath(job.output, i);
      if (as == ViewsAs::Animation && job.output.stemOnly && !job.format) view.format = ImageFormat::Webp;
      if (assembly)
        view.write = [assembly, i](RenderedImage image, const OutputDescription& output, const std::string& path) {
          return assembly->add(i, std::move(image), output, path);
        };
      view.label = job.label + " (view " + std::to_string(i) + ")";
      view.load = [load = job.load, i, views, as](ModelFiles& m, Warnings& w, const OutputSettler& settle) {
        LoadedRequest request = load(m, w, settle);
        turnView(request.scene, i, views, "--views");
        if (as != ViewsAs::Images) checkAssembly(request.scene.output, views, as, kMaxOutputPixels, "--views-as");
        return request;
      };
      turned.push_back(std::move(view));
    }
  }
  return turned;
}

// The jobs of a command rendered as one batch.
int renderCommandJobs(const RenderArgs& args, const CommandJobs& command) {
  const std::vector<BatchJob>& jobs = command.jobs;
  createOutputDirectories(jobs);
  // The Vulkan device (the loader, lavapipe and LLVM: ~100 ms) starts while the first models
  // load. setUpForRendering sets the process's environment, so it runs before that thread exists.
  std::future<std::unique_ptr<Renderer>> startingRenderer =
      std::async(std::launch::async, [options = setUpForRendering(args)] { return std::make_unique<Renderer>(options); });
  ThicknessBakes bakes(std::make_shared<bake::BakeCache>(cacheDirectory(args.cacheDir) + "/bake"));
  if (!args.bakeRedis.empty()) bakes.shareThrough(std::make_shared<RedisBakeStore>(args.bakeRedis, "--bake-redis"));
  BatchOptions options{args.verbose || std::getenv("LUCENT_DEBUG") != nullptr, args.quiet};
  if (command.shard) {  // a task's summary names its shard, and its report lies beside its images
    const Shard& shard = *command.shard;
    options.summaryPrefix = "shard " + shard.name() + ": ";
    options.reportPath =
        (fs::path(args.outDir) / ("lucent-report-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) + ".jsonl"))
            .string();
  }
  return renderBatch(jobs, std::move(startingRenderer), bakes, options);
}

}  // namespace

int renderCommand(const std::vector<std::string>& argv) {
  const std::optional<RenderArgs> args = parseRenderArgs(argv);
  if (!args) return 0;
  CommandJobs command = jobsOf(*args);
  command.jobs = turntableJobs(command.jobs, args->views, args->viewsAs);
  return renderCommandJobs(*args, command);
}

int validateCommand(const std::vector<std::string>& argv) {
  CLI::App app("Checks a scene against the schema and its model; prints every problem.", "validate");
  std::string input;
  app.add_option("scene", input, "the scene file (docs/scene.md)")->required();
  if (parseArguments(app, argv)) return 0;
  Warnings warnings;
  ModelFiles models;
  LoadedRequest req = loadRequest(input, SceneOverrides{}, models, warnings);
  if (req.scene.output.format) checkOutput(req.scene.output);
  resolveScene(req.scene, *req.model);
  printWarnings(warnings);
  std::cout << input << ": valid\n";
  if (const std::string choices = modelChoices(*req.model); !choices.empty()) std::cout << input << ": " << choices << "\n";
  return 0;
}

int demoCommand(const std::vector<std::string>& argv) {
  CLI::App app("Renders the built-in demo: a translucent torus lit from behind, on a dark background.", "demo");
  RenderArgs args;
  args.output = "lucent-demo.png";
  app.add_option("-o,--output", args.output, "the image")->capture_default_str();
  addCacheAndVerbosity(app, args);
  if (parseArguments(app, argv)) return 0;
  const auto loadDemo = [](ModelFiles&, Warnings&, const OutputSettler& settle) {
    LoadedRequest req;
    // As the talk shows the technique: against a dark background, a strong light behind the
    // model travelling towards the camera, which the thin parts let through and the thick ones
    // hold back, and a dim key from the upper left for the form.
    req.scene = parseScene(std::string(R"({
      "model": {"uri": "demo"},
      "camera": {"frame": {"azimuth": 20, "elevation": 30}},
      "lights": [
        {"type": "directional", "direction": [0.33, 0.38, 0.86], "intensity": 5, "color": [1.0, 0.92, 0.85], "translucencyScale": 2.5},
        {"type": "directional", "direction": [0.492, -0.766, -0.413], "intensity": 0.9}
      ],
      "environment": null,
      "ambient": {"color": [0.55, 0.6, 0.75], "intensity": 0.04},
      "materials": [{"match": "*", "translucency": {"power": 3, "distortion": 0.25, "ambient": 0.05, "scale": 2.0,
                     "tint": [1.0, 0.45, 0.3]}}],
      "output": {"width": 768, "height": 512, "background": [0.012, 0.012, 0.016, 1]}
    })"));
    req.model = demoModel();  // a torus carrying _THICKNESS: its translucency takes the thickness from the vertices
    req.sceneFiles = std::make_unique<DirectoryResolver>("");
    settle(req.scene.output);
    return req;
  };
  return renderCommandJobs(args, {{namedByOption(BatchJob{"demo", {fs::absolute(args.output).string()}, std::nullopt, loadDemo})}});
}

}  // namespace lucent
