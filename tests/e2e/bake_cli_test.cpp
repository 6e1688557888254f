// `lucent bake` and the bake step of `lucent render`, through the real binary.
#include <OpenImageIO/imageio.h>
#include <nlohmann/json.hpp>

#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

#include "cli_fixture.h"

namespace {

using namespace lucent::e2e;

std::string bytesOf(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

class Bake : public Cli {
 protected:
  std::string cache() const { return " --cache-dir " + path("cache"); }
  std::string bunnyScene(const std::string& thickness) const {
    return write("scene.json", R"({"model": {"uri": ")" + asset("StanfordBunny-5k/bunny.glb") + R"("},
      "materials": [{"match": "*", "translucency": {"scale": 2)" +
                                   thickness + R"(}}], "output": {"width": 64, "height": 64}})");
  }
  // The Khronos glTF validator (npm gltf-validator, installed by scripts/install-deps.sh).
  static Result validate(const std::string& file) {
    return shell("LUCENT_GLTF_VALIDATOR=" LUCENT_GLTF_VALIDATOR " node " LUCENT_SOURCE_DIR "/tests/e2e/validate_gltf.js " + file);
  }
  // The errors validate(file) named (each "CODE at POINTER: message"), without the file's name.
  static std::set<std::string> errorsOf(const Result& validation, const std::string& file) {
    std::set<std::string> errors;
    std::istringstream lines(validation.output);
    for (std::string line; std::getline(lines, line);)
      if (line.rfind(file + ": ", 0) == 0 && line.find(" at ") != std::string::npos) errors.insert(line.substr(file.size() + 2));
    return errors;
  }
};

TEST_F(Bake, RenderBakesOnlyWhatNeedsItAndOnlyOnce) {
  const std::string scene = bunnyScene(R"(, "thickness": {"bake": {"samples": 16, "resolution": 128}})");
  Result r = run("render " + scene + " -o " + path("a.png") + " -v" + cache());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "'base' texture baked")) << r.output;
  r = run("render " + scene + " -o " + path("b.png") + " -v" + cache());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "'base' texture from the cache")) << r.output;
  EXPECT_EQ(bytesOf(path("a.png")), bytesOf(path("b.png")));

  r = run("render " + bunnyScene(R"(, "thickness": {"value": 0.5})") + " -o " + path("c.png") + " -v" + cache());
  EXPECT_TRUE(contains(r.output, "0 materials needed a bake")) << r.output;
  r = run("render " + asset("Box/Box.glb") + " -o " + path("d.png") + " -v" + cache());  // nothing translucent
  EXPECT_TRUE(contains(r.output, "0 materials needed a bake")) << r.output;
}

TEST_F(Bake, ACorruptCacheEntryIsRebaked) {
  const std::string scene = bunnyScene(R"(, "thickness": {"bake": {"samples": 8, "resolution": 64}})");
  ASSERT_EQ(run("render " + scene + " -o " + path("a.png") + cache()).status, 0);
  size_t corrupted = 0;
  for (const auto& e : fs::recursive_directory_iterator(path("cache") + "/bake")) {
    std::fstream f(e.path(), std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(100);
    f.put('\x55');
    ++corrupted;
  }
  ASSERT_EQ(corrupted, 1u);
  const Result r = run("render " + scene + " -o " + path("b.png") + " -v" + cache());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "'base' texture baked")) << r.output;
  EXPECT_EQ(bytesOf(path("a.png")), bytesOf(path("b.png")));
}

TEST_F(Bake, MapsAsPngAndExrWithASummary) {
  Result r = run("bake " + asset("StanfordBunny-5k/bunny.glb") + " -o " + path("t.png") + " --samples 8 --resolution 64" + cache());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "rays in")) << r.output;
  EXPECT_TRUE(contains(r.output, "Mrays/s")) << r.output;
  EXPECT_TRUE(contains(r.output, "'base' texture 64x64")) << r.output;
  auto in = OIIO::ImageInput::open(path("t.png"));
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().nchannels, 1);
  EXPECT_EQ(in->spec().width, 64);
  EXPECT_EQ(in->spec().format, OIIO::TypeDesc::UINT16);
  r = run("bake " + asset("StanfordBunny-5k/bunny.glb") + " -o " + path("t.exr") + " --samples 8 --resolution 64" + cache());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "[cached]")) << "the same bake: " << r.output;
  EXPECT_TRUE(fs::exists(path("t.exr")));
}

TEST_F(Bake, SeveralMaterialsGiveOneMapEachOrAGlb) {
  // The milk truck: two materials with mirrored UVs (vertex mode in auto), two with clean ones.
  const std::string truck = asset("CesiumMilkTruck/CesiumMilkTruck.glb");
  Result r = run("bake " + truck + " -o " + path("truck.png") + " --samples 4 --resolution 32" + cache());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "baked per vertex")) << r.output;
  EXPECT_EQ(images(), 0u);
  r = run("bake " + truck + " -o " + path("truck.png") + " --samples 4 --resolution 32 --material glass --material window_trim" + cache());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(path("truck-glass.png")));
  EXPECT_TRUE(fs::exists(path("truck-window_trim.png")));
  r = run("bake " + truck + " -o " + path("truck.glb") + " --samples 4 --resolution 32" + cache());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "'wheels' vertex (UVs overlap")) << r.output;
  const Result v = validate(path("truck.glb"));
  EXPECT_EQ(v.status, 0) << v.output;
}

TEST_F(Bake, TheBakedGlbRendersWithoutBaking) {
  const std::string bunny = asset("StanfordBunny-5k/bunny.glb");
  for (const char* mode : {"texture", "vertex"}) {
    const std::string out = path(std::string("baked-") + mode + ".glb");
    Result r = run("bake " + bunny + " -o " + out + " --samples 8 --resolution 64 --mode " + mode + cache());
    ASSERT_EQ(r.status, 0) << r.output;
    const Result v = validate(out);
    EXPECT_EQ(v.status, 0) << v.output;
    r = run("render " + out + " -o " + path(std::string("r-") + mode + ".png") + " -v" + cache());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "translucency path on")) << r.output;
    EXPECT_TRUE(contains(r.output, "0 materials needed a bake")) << r.output;
  }
}

TEST_F(Bake, BadInputExitsTwoNamingItAndWritesNothing) {
  const std::string bunny = asset("StanfordBunny-5k/bunny.glb");
  const struct {
    std::string args, named;
  } cases[] = {
      {bunny + " -o " + path("x.png") + " --material nosuch", "nosuch"},
      {bunny + " -o " + path("x.png") + " --samples 0", "--samples"},
      {bunny + " -o " + path("x.png") + " --resolution 9000", "--resolution"},
      {bunny + " -o " + path("x.png") + " --mode sideways", "--mode"},
      {bunny + " -o " + path("x.png") + " --mode vertex", "--mode"},
      {bunny + " -o " + path("x.tiff"), "-o"},
      {path("missing.glb") + " -o " + path("x.png"), "missing.glb"},
      {write("future.gltf", R"({"asset": {"version": "2.0"}, "extensionsUsed": ["KHR_future_compression"],
         "extensionsRequired": ["KHR_future_compression"], "scenes": [{"nodes": []}]})") +
           " -o " + path("x.glb"),
       "KHR_future_compression"},
      {write("points.gltf", R"({"asset": {"version": "2.0"}, "buffers": [{"byteLength": 36,
         "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}],
         "bufferViews": [{"buffer": 0, "byteLength": 36}],
         "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]}],
         "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "mode": 0}]}], "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]})") +
           " -o " + path("x.png"),
       "no triangles"},
  };
  for (const auto& c : cases) {
    const Result r = run("bake " + c.args + cache());
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, c.named)) << c.args << "\n" << r.output;
    EXPECT_FALSE(contains(r.output, "failure")) << r.output;
  }
  EXPECT_EQ(images(), 2u) << "only points.gltf and future.gltf";
}

// KHR_materials_variants: two primitives share a material but not its mappings, so the loader
// gives the second a copy of it; the bake folds the copy back, and the file written carries
// the material's values on both primitives, with no warning of a primitive left out.
TEST_F(Bake, APrimitiveWhoseVariantsDifferIsBakedWithItsMaterial) {
  std::ifstream in(asset("Box/glTF/Box.gltf"));
  nlohmann::json box = nlohmann::json::parse(in);
  box["extensionsUsed"] = {"KHR_materials_variants"};
  box["extensions"]["KHR_materials_variants"]["variants"] = {{{"name", "blue"}}};
  box["materials"].push_back(box["materials"][0]);
  box["meshes"].push_back(box["meshes"][0]);
  box["meshes"][1]["primitives"][0]["extensions"]["KHR_materials_variants"]["mappings"] = {{{"material", 1}, {"variants", {0}}}};
  box["nodes"].push_back({{"mesh", 1}, {"translation", {2, 0, 0}}});
  box["scenes"][0]["nodes"].push_back(static_cast<int>(box["nodes"].size()) - 1);
  write("variants.gltf", box.dump());
  fs::copy_file(asset("Box/glTF/Box0.bin"), path("Box0.bin"));
  const Result r = run("bake " + path("variants.gltf") + " -o " + path("baked.glb") + " --samples 2 --mode vertex" + cache());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_FALSE(contains(r.output, "without a material")) << r.output;
  std::ifstream glb(path("baked.glb"), std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(glb)), {});
  ASSERT_GT(bytes.size(), 20u);
  uint32_t length = 0;
  std::memcpy(&length, bytes.data() + 12, 4);
  const nlohmann::json baked = nlohmann::json::parse(std::string(bytes.data() + 20, length));
  for (const auto& mesh : baked["meshes"])
    for (const auto& primitive : mesh["primitives"]) EXPECT_TRUE(primitive["attributes"].contains("_THICKNESS")) << primitive.dump();
}

TEST_F(Bake, EveryTestAssetBakesOrIsRefusedClearly) {
  size_t baked = 0;
  for (const auto& e : fs::recursive_directory_iterator(LUCENT_ASSETS_DIR)) {
    const std::string ext = e.path().extension().string();
    if (ext != ".glb" && ext != ".gltf") continue;
    const std::string out = path("out.glb");
    const Result r = run("bake " + e.path().string() + " -o " + out + " --samples 2 --resolution 32" + cache());
    if (r.status == 2) {
      EXPECT_TRUE(contains(r.output, "requires") || contains(r.output, "no triangles")) << e.path() << "\n" << r.output;
      continue;
    }
    ASSERT_EQ(r.status, 0) << e.path() << "\n" << r.output;
    ++baked;
    // The output is valid, or has only the errors of its input: ClearCoatTest's coat normal map
    // without tangents (MESH_PRIMITIVE_NO_TANGENT_SPACE) is the file's own.
    const Result v = validate(out);
    if (v.status != 0) {
      const std::string in = e.path().string();
      const std::set<std::string> own = errorsOf(validate(in), in);
      EXPECT_FALSE(own.empty()) << e.path() << "\n" << v.output;
      for (const std::string& error : errorsOf(v, out)) EXPECT_TRUE(own.count(error)) << e.path() << ": the bake added " << error;
    }
    fs::remove(out);
  }
  EXPECT_GE(baked, 15u);
}

// A bake cache on a shared filesystem, as the tasks of a sweep share it: four processes bake
// the same model into one cache at once. Each writes its entry to a temporary name and renames
// it, so every process succeeds with the same image, the cache ends with one whole entry and
// no temporary file, and the next render reads it instead of baking.
TEST_F(Bake, ProcessesBakingOneModelAtOnceShareOneWholeEntry) {
  const std::string scene = bunnyScene(R"(, "thickness": {"bake": {"samples": 32, "resolution": 128}})");
  std::string script = "status=0; ";
  for (int i = 0; i < 4; ++i)
    script += std::string(LUCENT_BINARY) + " render " + scene + " -o " + path("p" + std::to_string(i) + ".png") + " -q" + cache() +
              " & pids=\"$pids $!\"; ";
  script += "for p in $pids; do wait $p || status=1; done; exit $status";
  const Result r = shell("bash -c '" + script + "'");
  ASSERT_EQ(r.status, 0) << r.output;
  for (int i = 1; i < 4; ++i) EXPECT_EQ(bytesOf(path("p" + std::to_string(i) + ".png")), bytesOf(path("p0.png"))) << i;
  size_t entries = 0, temporary = 0;
  for (const auto& e : fs::directory_iterator(path("cache/bake"))) {
    entries += e.path().extension() == ".bake";
    temporary += e.path().filename().string().find(".tmp") != std::string::npos;
  }
  EXPECT_EQ(entries, 1u);
  EXPECT_EQ(temporary, 0u);
  const Result again = run("render " + scene + " -o " + path("again.png") + " -v" + cache());
  EXPECT_TRUE(contains(again.output, "'base' texture from the cache")) << again.output;
  EXPECT_EQ(bytesOf(path("again.png")), bytesOf(path("p0.png")));
}

}  // namespace
