#include "cli/bake_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>

#include "cli/bake_progress.h"
#include "cli/cache_dir.h"
#include "cli/command_line.h"
#include "core/file_resolver.h"
#include "gltf/gltf_loader.h"
#include "image/image_output.h"
#include "pipeline/bake_output.h"
#include "pipeline/thickness_bakes.h"

namespace lucent {
namespace {

namespace fs = std::filesystem;

struct BakeArgs {
  std::string input, output, cacheDir;
  std::vector<std::string> materials;
  bake::Settings settings;
  int bitDepth = 16;
};

// What --help shows a setting's value as: INT, NUMBER, R[,G,B], auto|texture|vertex.
std::string typeName(const bake::SettingDescription& d) {
  switch (d.kind) {
    case bake::SettingKind::Integer: return "INT";
    case bake::SettingKind::Length: return "NUMBER";
    case bake::SettingKind::Lengths: return "R[,G,B]";
    case bake::SettingKind::Choice: break;
  }
  std::string choices;
  for (std::string_view c : d.choices) choices += (choices.empty() ? "" : "|") + std::string(c);
  return choices;
}

// `lucent bake`'s arguments, or nullopt when --help was answered. A flag for each bake setting,
// with the query's name and the same table's range, default and help (bake_settings.h).
std::optional<BakeArgs> parseBakeArgs(const std::vector<std::string>& args) {
  CLI::App app(
      "Bakes the local thickness (inverted-normal ambient occlusion, docs/baking.md) of every material, or of those named by "
      "--material. PNG/EXR: one map, or OUT-<material>.png per material. GLB: the model with LUCENT_materials_translucency and the "
      "map or a _THICKNESS attribute.",
      "bake");
  BakeArgs r;
  app.add_option("model", r.input, "the model (.glb, .gltf)")->required();
  app.add_option("-o,--output", r.output, "OUT.glb, OUT.png or OUT.exr")->required();
  app.add_option("--material", r.materials, "bake this material only (repeatable)");
  std::map<std::string_view, std::string> texts;
  std::vector<std::pair<const bake::SettingDescription*, CLI::Option*>> given;
  for (const bake::SettingDescription& d : bake::userSettings())
    given.emplace_back(&d, app.add_option("--" + std::string(d.flag), texts[d.flag], std::string(d.help) + "; " + bake::rangeAndDefault(d))
                               ->type_name(typeName(d)));
  app.add_option("--bit-depth", r.bitDepth, "PNG depth; EXR is 32-bit float")->check(CLI::IsMember({8, 16}))->capture_default_str();
  app.add_option("--cache-dir", r.cacheDir, "the bake cache's parent folder");
  if (parseArguments(app, args)) return std::nullopt;
  for (const auto& [d, option] : given)
    if (option->count()) bake::setFromText(r.settings, *d, texts[d->flag], "--" + std::string(d->flag));
  return r;
}

BakeOutput outputOf(const std::string& path) {
  const std::string extension = fs::path(path).extension().string();
  const std::optional<BakeOutput> output = bakeOutputNamed(extension.empty() ? "" : extension.substr(1));
  if (!output) throw InputError("-o", "the output must end in .glb, .png or .exr, got '" + path + "'");
  return *output;
}

std::string fileSafe(const std::string& name, int index) {
  std::string out;
  for (char c : name) out += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ? c : '_';
  return out.empty() ? "material" + std::to_string(index) : out;
}

std::string mapPath(const std::string& output, const std::string& material, int index, bool several) {
  if (!several) return output;
  const fs::path p(output);
  return (p.parent_path() / (p.stem().string() + "-" + fileSafe(material, index) + p.extension().string())).string();
}

void checkBakeArgs(const BakeArgs& args, BakeOutput output) {
  if (output != BakeOutput::Glb && args.settings.mode == bake::Mode::Vertex)
    throw InputError("--mode", "vertex values cannot be written as an image; write a .glb");
}

// The model as the file's materials draw it: the loader's copies for KHR_materials_variants
// (Material::copyOf) folded back into their originals, so that a glTF material's bake covers
// every primitive of it, as the file written carries one map or set of values for each.
std::shared_ptr<const Model> asFileMaterials(std::shared_ptr<const Model> model) {
  const auto isCopy = [&](const Primitive& p) { return model->materials[p.material].copyOf >= 0; };
  if (std::none_of(model->primitives.begin(), model->primitives.end(), isCopy)) return model;
  auto folded = std::make_shared<Model>(*model);
  for (Primitive& p : folded->primitives)
    if (isCopy(p)) p.material = model->materials[p.material].copyOf;
  return folded;
}

// Each material in turn, with its progress (bake_progress.h). Asked for by name: no ray budget.
std::vector<MaterialBake> bakeEach(const std::shared_ptr<const Model>& model, const std::vector<int>& materials, const BakeArgs& args) {
  ThicknessBakes bakes(std::make_shared<bake::BakeCache>(cacheDirectory(args.cacheDir) + "/bake"), 0);
  std::vector<MaterialBake> results;
  BakeProgress progress(false);
  for (int m : materials) {
    const std::string label = "'" + model->materials[m].name + "'";
    try {
      results.push_back(bakes.bakeMaterial(model, m, args.settings, [&](double f) { progress(label, f); }));
    } catch (const bake::BakeError& e) {
      throw InputError("--" + bake::flagOf(e.field), "cannot bake material '" + model->materials[m].name + "': " + e.what());
    }
  }
  return results;
}

// One map a material (PNG or EXR; texture bakes only), named after it when there are several.
// Every map is encoded before the first is written: a bake per vertex among them writes none.
std::string writeMaps(const std::vector<MaterialBake>& results, const BakeArgs& args, BakeOutput output) {
  std::vector<std::pair<std::string, std::vector<uint8_t>>> files;
  for (const MaterialBake& b : results)
    files.emplace_back(mapPath(args.output, b.name, b.material, results.size() > 1),
                       thicknessMapFile(b, output, args.bitDepth, args.input, "write a .glb"));
  std::string written;
  for (const auto& [path, bytes] : files) {
    writeFileAtomically(path, bytes);
    written += (written.empty() ? "" : ", ") + path;
  }
  return written;
}

// "lucent bake: N rays in S s (R Mrays/s); 'Skin' texture 512x512 [cached]; wrote OUT"
void printSummary(const std::vector<MaterialBake>& results, const std::string& written) {
  uint64_t rays = 0;
  double seconds = 0;
  std::string modes;
  for (const MaterialBake& b : results) {
    if (!b.cacheHit) {
      rays += b.result.rays;
      seconds += b.result.seconds;
    }
    modes += (modes.empty() ? "" : "; ") + ("'" + b.name + "' " + bake::modeName(b.result.mode));
    if (b.result.mode == bake::Mode::Texture)
      modes += " " + std::to_string(b.result.resolution) + "x" + std::to_string(b.result.resolution);
    if (!b.result.reason.empty()) modes += " (" + b.result.reason + ")";
    if (b.cacheHit) modes += " [cached]";
  }
  std::printf("lucent bake: %llu rays in %.2f s (%.1f Mrays/s); %s; wrote %s\n", static_cast<unsigned long long>(rays), seconds,
              seconds > 0 ? rays / seconds * 1e-6 : 0.0, modes.c_str(), written.c_str());
}

}  // namespace

int bakeCommand(const std::vector<std::string>& argv) {
  const std::optional<BakeArgs> parsed = parseBakeArgs(argv);
  if (!parsed) return 0;
  const BakeArgs& args = *parsed;
  const BakeOutput output = outputOf(args.output);
  checkBakeArgs(args, output);

  Warnings warnings;
  const std::vector<uint8_t> bytes = readFile(args.input);
  const DirectoryResolver files(fs::path(args.input).parent_path().string());
  const std::shared_ptr<const Model> model = asFileMaterials(loadModel(bytes, args.input, files, warnings));
  const std::vector<MaterialBake> results = bakeEach(model, materialsToBake(*model, args.materials, args.input, "--material"), args);

  std::string written = args.output;
  if (output == BakeOutput::Glb)
    writeFileAtomically(args.output, modelWithBakes(bytes, args.input, files, *model, results, warnings));
  else
    written = writeMaps(results, args, output);
  printWarnings(warnings);
  printSummary(results, written);
  return 0;
}

}  // namespace lucent
