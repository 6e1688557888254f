#include "render_command.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <future>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "batch_render.h"
#include "cache_dir.h"
#include "command_line.h"
#include "core/bounded_json.h"
#include "core/file_resolver.h"
#include "gpu/process_settings.h"
#include "gpu/renderer.h"
#include "image/image_output.h"
#include "model/procedural_mesh.h"
#include "number_text.h"
#include "render_request.h"
#include "scene/resolved_scene.h"
#include "scene/scene_description.h"
#include "thickness_bakes.h"

namespace lucent {
namespace {

namespace fs = std::filesystem;

const char* kRenderHelp =
    "usage: lucent render SCENE.json|MODEL.glb -o OUT [options]\n"
    "       lucent render INPUT... --out-dir DIR [options]\n"
    "       lucent render --manifest SWEEP.jsonl --out-dir DIR [options]\n"
    "Renders a scene (docs/scene.md), or a model as a thumbnail with every default. Many inputs\n"
    "render in one process, each to DIR/<input's name>.<format>; a manifest has one render a line,\n"
    "{\"output\": \"NAME.png\", \"scene\": {...}}, its models relative to the manifest. A render that\n"
    "fails is reported and the rest go on; the exit status is 0 only when every image was written.\n"
    "OUT's extension (.png .jpg .jpeg .webp .exr) is the format; a --format or output.format naming another\n"
    "is an error. In DIR the name follows --format, else output.format, else png.\n"
    "  --format png|jpeg|webp|exr\n"
    "  --width N, --height N   the output size, over the scene's\n"
    "  --cache-dir DIR         the bake and shader caches (default: $LUCENT_CACHE_DIR, else ~/.cache/lucent)\n"
    "  -v, --verbose           print stage timings and what the frame skipped\n"
    "  -q, --quiet             no progress (a bake's bar or line, a batch's progress line)\n";

struct RenderArgs {
  std::vector<std::string> inputs;
  std::string output, outDir, manifest, cacheDir;
  SizeOverride size;
  std::optional<ImageFormat> format;
  bool verbose = false, quiet = false, help = false;
};

ImageFormat parseFormat(const std::string& flag, const std::string& name) {
  const std::optional<ImageFormat> f = name.empty() ? std::nullopt : formatFromExtension("." + name);
  if (!f) throw InputError(flag, "'" + name + "' is not one of png, jpeg, webp, exr");
  return *f;
}

RenderArgs parseRenderArgs(const std::vector<std::string>& args) {
  RenderArgs r;
  for (ArgumentCursor c(args); c.next();) {
    const std::string& a = c.argument();
    if (a == "-o" || a == "--output")
      r.output = c.value();
    else if (a == "--out-dir")
      r.outDir = c.value();
    else if (a == "--manifest")
      r.manifest = c.value();
    else if (a == "--format")
      r.format = parseFormat(a, c.value());
    else if (a == "--width")
      r.size.width = static_cast<int>(parseInteger(a, c.value(), 1, 8192));
    else if (a == "--height")
      r.size.height = static_cast<int>(parseInteger(a, c.value(), 1, 8192));
    else if (a == "--cache-dir")
      r.cacheDir = c.value();
    else if (a == "-v" || a == "--verbose")
      r.verbose = true;
    else if (a == "-q" || a == "--quiet")
      r.quiet = true;
    else if (a == "-h" || a == "--help" || (!a.empty() && a[0] == '-'))
      takeCommonArgument(a, r.output, r.help, "");  // --help, or an unknown option
    else
      r.inputs.push_back(a);
  }
  return r;
}

// Sets the command's process settings (before any thread starts) and returns the options of
// its renderer.
RendererOptions setUpForRendering(const std::string& cacheDirFlag) {
  useMesaShaderCache(cacheDirectory(cacheDirFlag) + "/mesa");
  RendererOptions o;
  o.vulkan.validation = validationFromEnvironment();
  return o;
}

BatchJob jobOfInput(const std::string& input, JobOutput output, const RenderArgs& args) {
  return {input, std::move(output), args.format, [input, size = args.size](ModelFiles& m, Warnings& w, const OutputSettler& settle) {
            return loadRequest(input, size, m, w, settle);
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

// A manifest's output: a relative path below --out-dir, without "..", and an image's name.
// Links already inside --out-dir are followed: the directory is the user's own.
std::string manifestOutput(const nlohmann::json& entry, const std::string& where) {
  const std::string output = entry["output"].get<std::string>();
  try {
    checkRelativeUri(output, where);
  } catch (const InputError&) {
    throw InputError(where, "'" + output + "' must be a relative path inside --out-dir, without '..'");
  }
  formatOfOutputName(output, where);
  return fs::path(output).lexically_normal().string();
}

// A manifest's line: {"output": "NAME.png", "scene": {...}}. The scene is parsed and its output
// settled here, so that a line that cannot render stops the sweep before it starts; its model,
// relative to the manifest (or absolute), is read when the job runs.
BatchJob jobOfManifestLine(const std::string& line, const std::string& label, const RenderArgs& args) {
  const nlohmann::json entry = parseBoundedJson(line, kMaxSceneDepth + 1, label);
  if (!entry.is_object() || !entry.contains("output") || !entry["output"].is_string() || !entry.contains("scene") ||
      !entry["scene"].is_object())
    throw InputError(label, "a line is {\"output\": \"NAME.png\", \"scene\": {...}}");
  const std::string output = manifestOutput(entry, label + ": /output");
  SceneDescription scene = parseSceneAt(entry["scene"].dump(), label);
  BatchJob job{label, {(fs::path(args.outDir) / output).string()}, args.format, {}};
  OutputDescription settled = scene.output;
  settleJobOutput(job, settled, label + ": /output");
  job.load = [scene = std::move(scene), base = fs::path(args.manifest).parent_path(), size = args.size](
                 ModelFiles& m, Warnings& w, const OutputSettler& settle) { return loadScene(scene, base, size, m, w, settle); };
  return job;
}

// Every non-blank line of the manifest is a job. Lines that are not jobs are refused together,
// before anything is rendered: a sweep with a typo is fixed, not half run. A line is at most
// kMaxManifestLine bytes (a scene with its data: URIs belongs in a file of its own).
std::vector<BatchJob> jobsOfManifest(const RenderArgs& args) {
  constexpr size_t kMaxManifestLine = 16 << 20;
  std::ifstream text(args.manifest);
  if (!text) readFile(args.manifest);  // its error: missing, unreadable or not a file
  std::vector<BatchJob> jobs;
  std::vector<Problem> problems;
  std::set<std::string> outputs;
  std::string line;
  for (int number = 1; std::getline(text, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string label = args.manifest + ":" + std::to_string(number);
    try {
      if (line.size() > kMaxManifestLine)
        throw InputError(label, "the line is " + std::to_string(line.size()) + " bytes; at most " + std::to_string(kMaxManifestLine) +
                                    " are allowed", InputErrorKind::TooLarge);
      BatchJob job = jobOfManifestLine(line, label, args);
      if (!outputs.insert(job.output.path).second)
        throw InputError(label + ": /output", "writes " + job.output.path + ", as an earlier line does");
      jobs.push_back(std::move(job));
    } catch (const InputError& e) {
      problems.insert(problems.end(), e.problems().begin(), e.problems().end());
    }
  }
  if (!problems.empty()) throw InputError(problems);
  if (jobs.empty()) throw InputError(args.manifest, "has no lines to render");
  return jobs;
}

std::vector<BatchJob> jobsOf(const RenderArgs& args) {
  if (!args.manifest.empty()) {
    if (!args.inputs.empty()) throw InputError(args.inputs.front(), "unexpected argument (--manifest names the renders)");
    if (args.outDir.empty()) throw InputError("--manifest", "needs --out-dir DIR");
    return jobsOfManifest(args);
  }
  if (args.inputs.empty()) throw InputError("render", std::string("needs an input file\n") + kRenderHelp);
  if (!args.outDir.empty()) {
    if (!args.output.empty()) throw InputError("-o", "names one image; --out-dir takes the images of many");
    return jobsOfInputs(args);
  }
  if (args.inputs.size() > 1) throw InputError(args.inputs[1], "unexpected argument (several inputs need --out-dir DIR)");
  if (args.output.empty()) throw InputError("render", "needs -o OUT (or --out-dir DIR)");
  BatchJob job = jobOfInput(args.inputs.front(), {args.output}, args);
  OutputDescription asked;  // the name against --format, before anything is read
  settleJobOutput(job, asked, "-o");
  return {std::move(job)};
}

// The directories the jobs write into (a manifest's outputs may name subdirectories).
void createOutputDirectories(const std::vector<BatchJob>& jobs) {
  for (const BatchJob& job : jobs) {
    const fs::path dir = fs::path(job.output.path).parent_path();
    if (!dir.empty()) fs::create_directories(dir);
  }
}

std::string oneInput(const RenderArgs& args) {
  if (args.inputs.size() > 1) throw InputError(args.inputs[1], "unexpected argument (one input file is allowed)");
  return args.inputs.empty() ? "" : args.inputs.front();
}

// The jobs of a command rendered as one batch.
int renderCommandJobs(const RenderArgs& args, const std::vector<BatchJob>& jobs) {
  createOutputDirectories(jobs);
  // The Vulkan device (the loader, lavapipe and LLVM: ~100 ms) starts while the first models
  // load. setUpForRendering sets the process's environment, so it runs before that thread exists.
  std::future<std::unique_ptr<Renderer>> startingRenderer =
      std::async(std::launch::async, [options = setUpForRendering(args.cacheDir)] { return std::make_unique<Renderer>(options); });
  ThicknessBakes bakes(std::make_shared<bake::BakeCache>(cacheDirectory(args.cacheDir) + "/bake"));
  const BatchOptions options{args.verbose || std::getenv("LUCENT_DEBUG") != nullptr, !args.quiet && jobs.size() > 1 && isatty(STDERR_FILENO),
                             args.quiet};
  return renderBatch(jobs, std::move(startingRenderer), bakes, options);
}

}  // namespace

int renderCommand(const std::vector<std::string>& argv) {
  const RenderArgs args = parseRenderArgs(argv);
  if (args.help) {
    std::cout << kRenderHelp;
    return 0;
  }
  return renderCommandJobs(args, jobsOf(args));
}

int validateCommand(const std::vector<std::string>& argv) {
  RenderArgs args = parseRenderArgs(argv);
  const std::string input = oneInput(args);
  if (args.help || input.empty()) {
    std::cout << "usage: lucent validate SCENE.json\nChecks a scene against the schema and its model; prints every problem.\n";
    return args.help ? 0 : 2;
  }
  Warnings warnings;
  ModelFiles models;
  LoadedRequest req = loadRequest(input, args.size, models, warnings);
  if (req.scene.output.format) checkOutput(req.scene.output);
  resolveScene(req.scene, *req.model);
  printWarnings(warnings);
  std::cout << input << ": valid\n";
  return 0;
}

int demoCommand(const std::vector<std::string>& argv) {
  RenderArgs args = parseRenderArgs(argv);
  if (args.help) {
    std::cout << "usage: lucent demo [-o OUT.png] [-v]\nRenders the built-in demo: a translucent torus lit from behind.\n";
    return 0;
  }
  if (!args.inputs.empty()) throw InputError(args.inputs.front(), "unexpected argument (the demo renders a built-in model)");
  const std::string out = args.output.empty() ? "lucent-demo.png" : args.output;
  const auto loadDemo = [](ModelFiles&, Warnings&, const OutputSettler& settle) {
    LoadedRequest req;
    req.scene = parseScene(std::string(R"({
      "model": {"uri": "demo"},
      "camera": {"frame": {"azimuth": 20, "elevation": 35}},
      "materials": [{"match": "*", "translucency": {"power": 3, "distortion": 0.25, "ambient": 0.05, "scale": 2.0,
                     "tint": [1.0, 0.45, 0.3]}}],
      "output": {"width": 768, "height": 512}
    })"));
    req.model = demoModel();  // a torus carrying _THICKNESS: its translucency takes the thickness from the vertices
    req.sceneFiles = std::make_unique<DirectoryResolver>("");
    settle(req.scene.output);
    return req;
  };
  BatchJob demo{"demo", {fs::absolute(out).string()}, args.format, loadDemo};
  OutputDescription asked;
  settleJobOutput(demo, asked, "-o");
  return renderCommandJobs(args, {std::move(demo)});
}

}  // namespace lucent
