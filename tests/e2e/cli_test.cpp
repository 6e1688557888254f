// End to end: the real `lucent` binary, as a user or a thumbnail pipeline runs it.
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>

#include <OpenImageIO/imageio.h>
#include <webp/demux.h>
#include <nlohmann/json.hpp>

#include "budget_scale.h"
#include "cli_fixture.h"

extern char** environ;

namespace {

using namespace lucent::e2e;

TEST_F(Cli, VersionAndHelp) {
  EXPECT_EQ(run("--version").status, 0);
  EXPECT_EQ(run("--help").status, 0);
  EXPECT_EQ(run("render --help").status, 0);
  EXPECT_EQ(run("frobnicate").status, 2);
}

TEST_F(Cli, ThumbnailOfAModel) {
  const Result r = run("render " + asset("Box/Box.glb") + " -o " + path("box.png") + " --width 128 --height 96");
  ASSERT_EQ(r.status, 0) << r.output;
  auto in = OIIO::ImageInput::open(path("box.png"));
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().width, 128);
  EXPECT_EQ(in->spec().height, 96);
  EXPECT_EQ(in->spec().nchannels, 4);
}

TEST_F(Cli, SceneWithExrAndAovs) {
  const std::string scene = write("scene.json", R"({"model": {"uri": ")" + asset("StanfordBunny-5k/bunny.glb") + R"("},
    "materials": [{"match": "*", "translucency": {"thickness": {"value": 0.8}}}],
    "output": {"width": 64, "height": 64, "format": "exr", "bitDepth": 16, "aovs": ["albedo", "depth", "translucency"]}})");
  const Result r = run("render " + scene + " -o " + path("out.exr"));
  ASSERT_EQ(r.status, 0) << r.output;
  auto in = OIIO::ImageInput::open(path("out.exr"));
  ASSERT_TRUE(in);
  std::set<std::string> names(in->spec().channelnames.begin(), in->spec().channelnames.end());
  for (const char* c : {"R", "G", "B", "A", "albedo.R", "albedo.G", "albedo.B", "depth.Z", "translucency.R"})
    EXPECT_TRUE(names.count(c)) << c;
  EXPECT_EQ(in->spec().format, OIIO::TypeDesc::HALF);
}

// The largest resident size `lucent ARGS` reached, in bytes, measured for that process alone.
// An image's pixels as RGBA floats; none when it cannot be read.
std::vector<float> pixels(const std::string& file) {
  auto in = OIIO::ImageInput::open(file);
  if (!in) return {};
  const OIIO::ImageSpec& spec = in->spec();
  std::vector<float> p(size_t(spec.width) * spec.height * 4);
  in->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, p.data());
  return p;
}

double peakRssOf(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {LUCENT_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> pointers;
  for (std::string& a : argv) pointers.push_back(a.data());
  pointers.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, LUCENT_BINARY, nullptr, nullptr, pointers.data(), environ) != 0) return -1;
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "lucent " << args.front() << " failed";
  return usage.ru_maxrss * 1024.0;
}

// limits.md's frame memory: the targets and read-back of the AOVs asked for, not of all nine
// (issue 24: a 4096^2 EXR with one AOV took 8.0 GB).
TEST_F(Cli, FrameMemoryFollowsTheLayersAskedFor) {
  const std::string model = asset("StanfordBunny-5k/bunny.glb");
  const auto render = [&](int size, const std::string& aovs) {
    const std::string scene =
        write("frame.json", R"({"model": {"uri": ")" + model + R"("}, "output": {"width": )" + std::to_string(size) +
                                ", \"height\": " + std::to_string(size) + R"(, "format": "exr", "aovs": )" + aovs + "}}");
    return peakRssOf({"render", scene, "-o", path("frame.exr")});
  };
  const double process = render(64, "[]");
  const double perPixel = (render(2048, R"(["albedo"])") - process) / (2048.0 * 2048.0);
  std::printf("a 2048^2 EXR with one AOV: %.0f bytes a pixel above the process\n", perPixel);
  EXPECT_LT(perPixel, lucent::test::budget(160 + 90)) << "limits.md: 160 bytes a pixel, and 90 for each AOV";
}

TEST_F(Cli, EveryFormatFromTheExtension) {
  for (const char* ext : {"png", "jpg", "webp", "exr"}) {
    const Result r = run("render " + asset("Box/Box.glb") + " -o " + path(std::string("box.") + ext) + " --width 32 --height 32");
    EXPECT_EQ(r.status, 0) << ext << ": " << r.output;
    EXPECT_TRUE(fs::exists(path(std::string("box.") + ext))) << ext;
  }
}

TEST_F(Cli, BadSceneExitsTwoWithPointerAndNoFile) {
  const std::string scene =
      write("bad.json", R"({"model": {"uri": "x.glb"}, "lights": [{"type": "point", "position": [0,0,0], "intensty": 1}]})");
  const Result r = run("render " + scene + " -o " + path("out.png"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("/lights/0/intensty"), std::string::npos) << r.output;
  EXPECT_EQ(images(), 0u);
}

TEST_F(Cli, AnOutputIntoAMissingFolderIsRefusedAndAnUnwritableOneSaysWhy) {
  const Result missing = run("render " + asset("Box/Box.glb") + " -o " + path("no-such-folder/out.png"));
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.output.find("the folder '" + path("no-such-folder") + "' does not exist"), std::string::npos) << missing.output;
  EXPECT_FALSE(fs::exists(path("no-such-folder")));
  const Result unwritable = run("render " + asset("Box/Box.glb") + " -o /proc/out.png");
  EXPECT_NE(unwritable.status, 0);
  EXPECT_NE(unwritable.output.find("cannot write /proc/out.png: "), std::string::npos) << unwritable.output;
}

// issue 29: --help called width FLOAT, and --width 300.5 was "Value type not permitted by 'type'
// constraint"; a material match that selected nothing named no material; a manifest's missing
// model did not say where it was looked for.
TEST_F(Cli, IntegerFlagsMatchesAndMissingModelsSayWhatTheyExpect) {
  const Result help = run("render --help");
  EXPECT_NE(help.output.find("--width INT "), std::string::npos) << help.output;
  EXPECT_NE(help.output.find("--quality INT "), std::string::npos) << help.output;
  const std::string box = asset("Box/Box.glb");
  expectRefused("render " + box + " -o " + path("x.png"), {{"--width 300.5", "--width: expects a whole number, got '300.5'"},
                                                           {"--height 2e0.5", "--height: expects a whole number"}});
  EXPECT_EQ(run("render " + box + " -o " + path("x.png") + " --width 64 --height 64").status, 0) << "64 is whole";
  const std::string match = write(
      "match.json", R"({"model": {"uri": ")" + box + R"("}, "materials": [{"match": {"name": "skin"}, "baseColorFactor": [1, 0, 0, 1]}]})");
  expectRefused("render " + match + " -o " + path("y.png"), {{"", "no material is named 'skin' (the model's materials: 'Red' (0))"}});
  fs::create_directories(path("sweep"));
  const std::string manifest = write("sweep/sweep.jsonl", R"({"output": "a.png", "scene": {"model": {"uri": "bunny.glb"}}})"
                                                          "\n");
  const Result missing = run("render --manifest " + manifest + " --out-dir " + path("out"));
  EXPECT_NE(missing.output.find("bunny.glb: no such file (looked for in " + fs::canonical(path("sweep")).string()), std::string::npos)
      << missing.output;
}

// issue 29: a JPEG asked for over a transparent background dropped its alpha without a word.
TEST_F(Cli, AJpegOverATransparentBackgroundSaysItHoldsNoAlpha) {
  const std::string box = asset("Box/Box.glb");
  const Result asked = run("render " + box + " -o " + path("a.jpg") + " --background 0,0,0,0");
  EXPECT_EQ(asked.status, 0) << asked.output;
  EXPECT_NE(asked.output.find("a JPEG holds no alpha"), std::string::npos) << asked.output;
  for (const std::string& quiet :
       {"render " + box + " -o " + path("b.jpg"), "render " + box + " -o " + path("c.png") + " --background 0,0,0,0",
        "render " + box + " -o " + path("d.jpg") + " --background 1,1,1"})
    EXPECT_EQ(run(quiet).output.find("no alpha"), std::string::npos) << quiet;
}

// issue 27, item 6: --device chooses the Vulkan device. This machine has only lavapipe: cpu and
// auto render on it, gpu is a failure that says how to render instead.
TEST_F(Cli, TheDeviceFlagChoosesTheVulkanDevice) {
  const std::string box = asset("Box/Box.glb");
  for (const char* device : {"cpu", "auto"}) {
    const Result r = run("render " + box + " -o " + path("d.png") + " -v --device " + device);
    EXPECT_EQ(r.status, 0) << device << ": " << r.output;
    EXPECT_NE(r.output.find("rendering on llvmpipe"), std::string::npos) << r.output;
  }
  const Result gpu = run("render " + box + " -o " + path("g.png") + " --device gpu");
  if (gpu.status == 0) GTEST_SKIP() << "this machine has a GPU Vulkan device";
  EXPECT_EQ(gpu.status, 1) << gpu.output;
  EXPECT_NE(gpu.output.find("no Vulkan GPU device that lucent can render on (--device cpu renders on Mesa's lavapipe)"), std::string::npos)
      << gpu.output;
  EXPECT_FALSE(fs::exists(path("g.png")));
  expectRefused("render " + box + " -o " + path("t.png"), {{"--device tpu", "--device: tpu not in {cpu,gpu,auto}"}});
}

TEST_F(Cli, SizeOverridesAreCheckedToo) {
  const std::string scene = write("s.json", R"({"model": {"uri": ")" + asset("Box/Box.glb") + R"("}})");
  const Result r = run("render " + scene + " -o " + path("o.png") + " --width 8192 --height 8192");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("16777216"), std::string::npos) << r.output;
  EXPECT_EQ(images(), 0u);
}

TEST_F(Cli, ValidateReportsAndExits) {
  const std::string good = write("good.json", R"({"model": {"uri": ")" + asset("Box/Box.glb") + R"("}})");
  EXPECT_EQ(run("validate " + good).status, 0);
  const std::string bad =
      write("bad.json", R"({"model": {"uri": ")" + asset("Box/Box.glb") + R"("}, "materials": [{"match": {"name": "Nope"}}]})");
  const Result r = run("validate " + bad);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("/materials/0/match"), std::string::npos) << r.output;
}

TEST_F(Cli, CompressedModelsRenderAndUnknownRequiredExtensionsAreRefused) {
  for (const char* model : {"Box/glTF-Draco/Box.gltf", "StanfordBunny-144k/bunny-144k-meshopt.glb"}) {
    const Result r = run("render " + asset(model) + " -o " + path("compressed.png"));
    EXPECT_EQ(r.status, 0) << model << "\n" << r.output;
  }
  const Result r = run("render " + write("future.gltf", R"({"asset": {"version": "2.0"},
      "extensionsUsed": ["KHR_future_compression"], "extensionsRequired": ["KHR_future_compression"],
      "meshes": [], "nodes": [], "scenes": [{"nodes": []}]})") +
                       " -o " + path("future.png"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("KHR_future_compression"), std::string::npos) << r.output;
  EXPECT_EQ(images(), 2u) << "compressed.png and future.gltf, no future.png";
}

TEST_F(Cli, MissingAndTruncatedFiles) {
  Result r = run("render " + path("nope.glb") + " -o " + path("o.png"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("nope.glb"), std::string::npos) << r.output;
  std::ifstream src(asset("Box/Box.glb"), std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(src)), {});
  std::ofstream(path("cut.glb"), std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  r = run("render " + path("cut.glb") + " -o " + path("o.png"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_FALSE(fs::exists(path("o.png")));
}

TEST_F(Cli, Demo) {
  const Result r = run("demo -o " + path("demo.png"));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(path("demo.png")));
}

TEST_F(Cli, OutputNamesAndFormatsAgreeOrNothingIsRendered) {
  const std::string box = asset("Box/Box.glb");
  const std::string exrScene =
      write("exr.json", R"({"model": {"uri": ")" + box + R"("}, "output": {"width": 32, "height": 32, "format": "exr"}})");
  expectRefused("render",
                {
                    {box + " -o " + path("x.tiff"), "'" + path("x.tiff") + "' is not named as an image"},
                    {exrScene + " -o " + path("x.png"), "is named as png but output.format asks for exr"},
                    {box + " -o " + path("x.png") + " --format jpeg", "'" + path("x.png") + "' is named as png but --format asks for jpeg"},
                    {path("absent.glb") + " -o " + path("x.png") + " --format exr", "--format asks for exr"},  // before the model is read
                });
  EXPECT_EQ(images(), 0u);
  // With --out-dir the name follows the format: the scene's own, or png.
  const Result r = run("render " + exrScene + " " + box + " --out-dir " + path("out") + " --width 32 --height 32");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(path("out/exr.exr")));
  EXPECT_TRUE(fs::exists(path("out/Box.png")));
}

TEST_F(Cli, AovsWithAnEightBitFormatSayWhatToDo) {
  const std::string scene = write("aov.json", R"({"model": {"uri": "x.glb"}, "output": {"format": "png", "aovs": ["albedo"]}})");
  const Result r = run("validate " + scene);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("/output/aovs: AOVs are extra layers of an EXR image: set output.format to \"exr\""), std::string::npos)
      << r.output;
}

TEST_F(Cli, SceneFlagsSetTheirKeysAndTheSchemaChecksThem) {
  const std::string box = asset("Box/Box.glb");
  const Result r =
      run("render " + box + " -o " + path("red.png") + " --width 40 --height 30 --background 1,0,0 --antialias none --azimuth 75");
  ASSERT_EQ(r.status, 0) << r.output;
  auto in = OIIO::ImageInput::open(path("red.png"));
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().width, 40);
  EXPECT_EQ(in->spec().height, 30);
  std::vector<float> row(size_t(in->spec().width) * in->spec().nchannels);
  ASSERT_TRUE(in->read_scanline(0, 0, OIIO::TypeDesc::FLOAT, row.data()));
  const float* corner = row.data();
  EXPECT_FLOAT_EQ(corner[0], 1.0f);  // the background, opaque red (alpha 1 when three values are given)
  EXPECT_FLOAT_EQ(corner[1], 0.0f);
  EXPECT_FLOAT_EQ(corner[3], 1.0f);

  const std::string explicitCamera =
      write("cam.json", R"({"model": {"uri": ")" + box + R"("}, "camera": {"position": [3, 2, 3], "target": [0, 0, 0]}})");
  const std::string byId = write("id.json", R"({"model": {"id": ")" + std::string(64, 'a') + R"("}})");
  expectRefused("render", {
                              {byId + " -o " + path("i.png"), "/model/id: names a model uploaded to `lucent serve`"},
                              {box + " -o " + path("q.jpg") + " --quality 500", "--quality: Expected number less than or equal to 100"},
                              {box + " -o " + path("t.png") + " --tonemap filmic", "--tonemap: not an allowed value"},
                              {explicitCamera + " -o " + path("e.png") + " --azimuth 10", "--azimuth: turns the framing camera"},
                              {box + " -o " + path("b.png") + " --background 1,0", "--background"},
                              {box + " -o " + path("m.png") + " --metres-per-unit 0", "--metres-per-unit"},
                          });
  // The model's size in the world: the unit cube's bounding sphere, 1.732 units across, in centimetres.
  const Result sized = run("render " + box + " -o " + path("sized.png") + " --width 16 --height 16 --metres-per-unit 0.01 -v");
  ASSERT_EQ(sized.status, 0) << sized.output;
  EXPECT_NE(sized.output.find("model 0.01732 m across"), std::string::npos) << sized.output;
  const Result help = run("render --help");
  for (const char* flag : {"--background", "--azimuth", "--elevation", "--fov", "--antialias", "--exposure", "--tonemap", "--quality",
                           "--environment", "--format", "--out-dir", "--manifest", "--metres-per-unit"})
    EXPECT_NE(help.output.find(flag), std::string::npos) << flag;
}

// --environment: a file lights the model, none turns the environment off, and a file that is
// missing or not an environment is refused, naming it.
TEST_F(Cli, TheEnvironmentFlagTakesAFileOrNoneAndNamesABadOne) {
  const std::string box = asset("Box/Box.glb"), sky = path("sky.hdr");
  {
    auto out = OIIO::ImageOutput::create(sky);
    ASSERT_TRUE(out);
    const std::vector<float> orange(16 * 8 * 3, 0.5f);
    ASSERT_TRUE(out->open(sky, OIIO::ImageSpec(16, 8, 3, OIIO::TypeDesc::FLOAT)) && out->write_image(OIIO::TypeDesc::FLOAT, orange.data()));
    out->close();
  }
  const Result lit = run("render " + box + " -o " + path("lit.png") + " --width 32 --height 32 -v --environment " + sky);
  ASSERT_EQ(lit.status, 0) << lit.output;
  EXPECT_NE(lit.output.find("environment miss"), std::string::npos) << lit.output;
  const Result none = run("render " + box + " -o " + path("none.png") + " --width 32 --height 32 -v --environment none");
  ASSERT_EQ(none.status, 0) << none.output;
  EXPECT_NE(none.output.find("environment none"), std::string::npos) << none.output;
  const auto bytes = [&](const std::string& name) {
    std::ifstream in(path(name), std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_NE(bytes("lit.png"), bytes("none.png"));
  const std::string notAnImage = write("sky.txt", "not an image");
  expectRefused("render",
                {
                    {box + " -o " + path("x.png") + " --environment " + notAnImage, "neither a Radiance .hdr nor an OpenEXR image"},
                    {box + " -o " + path("y.png") + " --environment " + path("missing.hdr"), "missing.hdr"},
                });
}

TEST_F(Cli, AJpegOfTheDefaultTransparentBackgroundIsWhite) {
  const Result r = run("render " + asset("Box/Box.glb") + " -o " + path("box.jpg") + " --width 48 --height 32");
  ASSERT_EQ(r.status, 0) << r.output;
  auto in = OIIO::ImageInput::open(path("box.jpg"));
  ASSERT_TRUE(in);
  std::vector<float> row(size_t(in->spec().width) * in->spec().nchannels);
  ASSERT_TRUE(in->read_scanline(0, 0, OIIO::TypeDesc::FLOAT, row.data()));
  for (int c = 0; c < 3; ++c) EXPECT_GT(row[c], 0.9f) << "channel " << c;  // white, JPEG's ringing aside (it was 0, black)
}

// KHR_materials_variants from the command line: --variant chooses one, validate and -v list
// them, an unknown one is refused with the list.
TEST_F(Cli, AVariantIsChosenByNameAndTheModelsAreListed) {
  std::ifstream in(asset("Box/glTF/Box.gltf"));
  nlohmann::json box = nlohmann::json::parse(in);
  box["extensionsUsed"] = {"KHR_materials_variants"};
  box["extensions"]["KHR_materials_variants"]["variants"] = {{{"name", "blue"}}, {{"name", "green"}}};
  nlohmann::json blue = box["materials"][0], green = box["materials"][0];
  blue["pbrMetallicRoughness"]["baseColorFactor"] = {0, 0, 1, 1};
  green["pbrMetallicRoughness"]["baseColorFactor"] = {0, 1, 0, 1};
  box["materials"].push_back(blue);
  box["materials"].push_back(green);
  box["meshes"][0]["primitives"][0]["extensions"]["KHR_materials_variants"]["mappings"] = {{{"material", 1}, {"variants", {0}}},
                                                                                           {{"material", 2}, {"variants", {1}}}};
  write("variants.gltf", box.dump());
  fs::copy_file(asset("Box/glTF/Box0.bin"), path("Box0.bin"));
  const Result r = run("render " + path("variants.gltf") + " --variant green -o " + path("green.png") + " --width 32 --height 32 -v");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("variants (model.variant) 'blue', 'green'"), std::string::npos) << r.output;
  auto image = OIIO::ImageInput::open(path("green.png"));
  ASSERT_TRUE(image);
  std::vector<float> pixels(32 * 32 * 4);
  ASSERT_TRUE(image->read_image(0, 0, 0, 4, OIIO::TypeDesc::FLOAT, pixels.data()));
  const float* centre = &pixels[(16 * 32 + 16) * 4];
  EXPECT_GT(centre[1], 2 * std::max(centre[0], centre[2])) << "the green variant is drawn";
  const std::string scene = write("scene.json", R"({"model": {"uri": "variants.gltf"}})");
  const Result v = run("validate " + scene);
  EXPECT_EQ(v.status, 0) << v.output;
  EXPECT_NE(v.output.find("variants (model.variant) 'blue', 'green'"), std::string::npos) << v.output;
  const Result unknown = run("render " + path("variants.gltf") + " --variant red -o " + path("red.png"));
  EXPECT_EQ(unknown.status, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("no variant is named 'red' (the model's variants: 'blue', 'green')"), std::string::npos) << unknown.output;
}

// Animation time from the command line: --animation and --time pose CesiumMan (the scene key
// model.animation the same), validate and -v list the clips, an unknown one is refused with
// the list, and each pose bakes once: the bake of one time is not the bake of another.
TEST_F(Cli, AnAnimationPosesTheModelAndEachPoseBakesOnce) {
  const std::string man = asset("CesiumMan/CesiumMan.glb");
  const std::string scene = write("walk.json", R"({"model": {"uri": ")" + man + R"(", "animation": {"clip": 0, "time": 1.2}},
    "materials": [{"match": "*", "translucency": {"thickness": {"bake": {"samples": 4, "resolution": 32}}}}],
    "output": {"width": 48, "height": 48}})");
  const std::string cache = " --cache-dir " + path("cache");
  Result r = run("render " + scene + " -o " + path("walk.png") + " -v" + cache);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("animations (model.animation) 0 'animation 0' (0.04167-2 s)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("'Cesium_Man-effect' texture baked"), std::string::npos) << r.output;
  r = run("render " + scene + " -o " + path("again.png") + " -v" + cache);
  EXPECT_NE(r.output.find("'Cesium_Man-effect' texture from the cache"), std::string::npos) << r.output;
  r = run("render " + scene + " --time 0.4 -o " + path("stride.png") + " -v" + cache);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("'Cesium_Man-effect' texture baked"), std::string::npos) << r.output;
  EXPECT_NE(pixels(path("walk.png")), pixels(path("stride.png")));
  ASSERT_EQ(run("render " + man + " --animation 'animation 0' --time 1.2 -o " + path("flags.png") + " --width 48 --height 48").status, 0);
  ASSERT_EQ(run("render " + man + " -o " + path("rest.png") + " --width 48 --height 48").status, 0);
  EXPECT_NE(pixels(path("flags.png")), pixels(path("rest.png"))) << "the flags pose it";
  const Result v = run("validate " + scene);
  EXPECT_EQ(v.status, 0) << v.output;
  EXPECT_NE(v.output.find("animations (model.animation) 0 'animation 0' (0.04167-2 s)"), std::string::npos) << v.output;
  const Result unknown = run("render " + man + " --animation run -o " + path("run.png"));
  EXPECT_EQ(unknown.status, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("/model/animation/clip: the model has no animation named 'run' (its animations: 0 'animation 0'"),
            std::string::npos)
      << unknown.output;
  const Result negative = run("render " + man + " --time -1 -o " + path("neg.png"));
  EXPECT_EQ(negative.status, 2) << negative.output;
  EXPECT_NE(negative.output.find("--time"), std::string::npos) << negative.output;
}

// --gltf-camera names the glTF's camera: Box has none, and the refusal says so by the flag's key.
TEST_F(Cli, TheGltfCameraFlagNamesTheFilesCamera) {
  const Result r = run("render " + asset("Box/Box.glb") + " --gltf-camera 0 -o " + path("box.png"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("/camera/gltfCamera: camera 0 does not exist; the model has 0 cameras"), std::string::npos) << r.output;
}

// --views N: a turntable of N images, each a quarter turn apart here, named OUT-i; the first is
// the render of a turntable framing without --views, the others differ; an explicit camera is
// refused by the flag.
TEST_F(Cli, ATurntableWritesOneImageAView) {
  const std::string box = asset("BoxTextured/BoxTextured.glb");
  Result r = run("render " + box + " --views 4 -o " + path("turn.png") + " --width 48 --height 48");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::string turntable =
      write("turntable.json", R"({"model": {"uri": ")" + box + R"("}, "camera": {"frame": {"turntable": true}}})");
  ASSERT_EQ(run("render " + turntable + " -o " + path("plain.png") + " --width 48 --height 48").status, 0);
  EXPECT_EQ(pixels(path("turn-0.png")), pixels(path("plain.png")));
  for (int i = 1; i < 4; ++i) EXPECT_NE(pixels(path("turn-" + std::to_string(i) + ".png")), pixels(path("turn-0.png"))) << i;
  EXPECT_FALSE(fs::exists(path("turn-4.png")));
  const std::string scene =
      write("explicit.json", R"({"model": {"uri": ")" + box + R"("}, "camera": {"position": [0, 0, 3], "target": [0, 0, 0]}})");
  r = run("render " + scene + " --views 2 -o " + path("e.png"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--views: turns the framing camera"), std::string::npos) << r.output;
}

// An animated WebP's frames (libwebpdemux's decoder), RGBA floats, and each one's end in ms.
struct Animation {
  int width = 0, height = 0, loops = -1;
  std::vector<std::vector<float>> frames;
  std::vector<int> endsMs;
};

Animation decodeAnimation(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const WebPData data{reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()};
  WebPAnimDecoderOptions options;
  WebPAnimDecoderOptionsInit(&options);
  options.color_mode = MODE_RGBA;
  Animation a;
  WebPAnimDecoder* decoder = WebPAnimDecoderNew(&data, &options);
  if (!decoder) return a;
  WebPAnimInfo info;
  WebPAnimDecoderGetInfo(decoder, &info);
  a.width = int(info.canvas_width), a.height = int(info.canvas_height), a.loops = int(info.loop_count);
  uint8_t* rgba = nullptr;
  int end = 0;
  while (WebPAnimDecoderHasMoreFrames(decoder) && WebPAnimDecoderGetNext(decoder, &rgba, &end)) {
    a.frames.emplace_back(size_t(a.width) * a.height * 4);
    for (size_t i = 0; i < a.frames.back().size(); ++i) a.frames.back()[i] = rgba[i] / 255.0f;
    a.endsMs.push_back(end);
  }
  WebPAnimDecoderDelete(decoder);
  return a;
}

// Of RGBA pixels, premultiplied: what a colour is under a transparent pixel is not compared
// (lossy WebP does not keep it).
double meanAbsoluteDifference(const std::vector<float>& a, const std::vector<float>& b) {
  if (a.size() != b.size() || a.empty()) return 1e9;
  double sum = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    const size_t alpha = i - i % 4 + 3;
    sum += i == alpha ? std::abs(a[i] - b[i]) : std::abs(a[i] * a[alpha] - b[i] * b[alpha]);
  }
  return sum / double(a.size());
}

// --views-as sheet: one image, ceil(sqrt(N)) views a row, each cell exactly the view
// --views-as images writes; animation: one looping animated WebP, 100 ms a view, each frame
// that view within WebP's lossy steps (nearer it than any other view); an animation not
// named .webp is refused by the flag, and nothing is written.
TEST_F(Cli, ATurntableAsOneSheetOrOneAnimation) {
  const std::string box = asset("BoxTextured/BoxTextured.glb"), size = " --width 48 --height 40";
  ASSERT_EQ(run("render " + box + " --views 4 -o " + path("turn.png") + size).status, 0);
  std::vector<std::vector<float>> views;
  for (int i = 0; i < 4; ++i) views.push_back(pixels(path("turn-" + std::to_string(i) + ".png")));

  Result r = run("render " + box + " --views 4 --views-as sheet -o " + path("sheet.png") + size);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find(path("sheet.png")), std::string::npos) << r.output;
  const std::vector<float> sheet = pixels(path("sheet.png"));
  ASSERT_EQ(sheet.size(), size_t(96) * 80 * 4);
  for (int v = 0; v < 4; ++v)
    for (int y = 0; y < 40; ++y)
      for (int x = 0; x < 48 * 4; ++x)
        ASSERT_EQ(sheet[((size_t(v / 2) * 40 + y) * 96 + size_t(v % 2) * 48) * 4 + x], views[v][size_t(y) * 48 * 4 + x]) << v;

  r = run("render " + box + " --views 4 --views-as animation -o " + path("turn.webp") + size);
  ASSERT_EQ(r.status, 0) << r.output;
  const Animation a = decodeAnimation(path("turn.webp"));
  EXPECT_EQ(a.width, 48);
  EXPECT_EQ(a.height, 40);
  EXPECT_EQ(a.loops, 0);  // forever
  ASSERT_EQ(a.frames.size(), 4u);
  for (int v = 0; v < 4; ++v) {
    EXPECT_EQ(a.endsMs[v], 100 * (v + 1));
    const double own = meanAbsoluteDifference(a.frames[v], views[v]);
    EXPECT_LT(own, 0.02) << v;
    for (int other = 0; other < 4; ++other)
      if (other != v) EXPECT_LT(own, meanAbsoluteDifference(a.frames[v], views[other])) << v << " against " << other;
  }

  r = run("render " + box + " --views 2 --views-as animation -o " + path("turn-animation.png") + size);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--views-as: an animation is an animated WebP, not png"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(path("turn-animation.png")));
}

// A model that requires KHR_materials_iridescence is drawn with its film (shading.md K0-K3).
TEST_F(Cli, AModelThatRequiresIridescenceIsDrawnWithIt) {
  std::ifstream in(asset("Box/glTF/Box.gltf"));
  nlohmann::json box = nlohmann::json::parse(in);
  box["extensionsUsed"] = {"KHR_materials_iridescence"};
  box["extensionsRequired"] = {"KHR_materials_iridescence"};
  box["materials"][0]["extensions"]["KHR_materials_iridescence"] = {{"iridescenceFactor", 1.0}};
  write("film.gltf", box.dump());
  fs::copy_file(asset("Box/glTF/Box0.bin"), path("Box0.bin"));
  const Result r = run("render " + path("film.gltf") + " -o " + path("film.png") + " --width 32 --height 32");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("is not drawn"), std::string::npos) << r.output;
  ASSERT_EQ(run("render " + asset("Box/glTF/Box.gltf") + " -o " + path("plain.png") + " --width 32 --height 32").status, 0);
  EXPECT_NE(pixels(path("film.png")), pixels(path("plain.png"))) << "the film is drawn";
}

TEST_F(Cli, ABakeInsideARenderSaysSoUnlessQuietOrCached) {
  const std::string scene = write("bake.json", R"({"model": {"uri": ")" + asset("StanfordBunny-5k/bunny.glb") + R"("},
    "materials": [{"match": "*", "translucency": {"thickness": {"bake": {"samples": 8, "resolution": 64}}}}],
    "output": {"width": 32, "height": 32}})");
  const std::string render = "render " + scene + " -o " + path("out.png") + " --cache-dir ";
  const Result quiet = run(render + path("cache-q") + " -q");
  ASSERT_EQ(quiet.status, 0) << quiet.output;
  EXPECT_EQ(quiet.output.find("baking"), std::string::npos) << quiet.output;
  const Result told = run(render + path("cache"));  // not a terminal: one line a material
  ASSERT_EQ(told.status, 0) << told.output;
  const std::string line = "lucent: baking 'base'\n";
  const size_t at = told.output.find(line);
  ASSERT_NE(at, std::string::npos) << told.output;
  EXPECT_EQ(told.output.find("baking", at + line.size()), std::string::npos) << "once: " << told.output;
  const Result cached = run(render + path("cache"));
  ASSERT_EQ(cached.status, 0) << cached.output;
  EXPECT_EQ(cached.output.find("baking"), std::string::npos) << cached.output;
}

}  // namespace

// `lucent fit` as a user runs it on their own references: the committed skin manifest, a short
// search, the result written; and manifests it cannot use refused, naming what and where.
TEST_F(Cli, FitWritesTheFittedTranslucencyAndEveryView) {
  const std::string manifest = std::string(LUCENT_SOURCE_DIR) + "/tests/fit/skin.fit.json";
  const Result r = run("fit " + manifest + " --evaluations 10 --falloff linear -o " + path("fit.json"));
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(path("fit.json"));
  const nlohmann::json fit = nlohmann::json::parse(in);
  EXPECT_EQ(fit["views"].size(), 8u);
  EXPECT_EQ(fit["translucency"]["thickness"]["bake"]["falloff"], "linear");
  // The fit lowers the training views' error taken together (one view alone may rise).
  double defaultSquares = 0;
  int training = 0;
  for (const auto& v : fit["views"]) {
    EXPECT_GT(v["default"]["relative"].get<double>(), 0) << v["name"];
    if (v["split"] != "train") continue;
    defaultSquares += std::pow(v["default"]["relative"].get<double>(), 2);
    ++training;
  }
  EXPECT_EQ(training, 4);
  EXPECT_LT(fit["trainingError"].get<double>(), std::sqrt(defaultSquares / training));
  EXPECT_NE(r.output.find("head-back"), std::string::npos) << r.output;
}

TEST_F(Cli, FitRefusesManifestsItCannotUse) {
  write("sphere.json", R"({"model": {"uri": ")" + std::string(LUCENT_SOURCE_DIR) + R"(/tests/fit/shapes/sphere.glb"},
                           "materials": [{"match": "*", "translucency": {}}], "output": {"width": 64, "height": 64}})");
  write("opaque.json", R"({"model": {"uri": ")" + std::string(LUCENT_SOURCE_DIR) + R"(/tests/fit/shapes/sphere.glb"},
                           "output": {"width": 32, "height": 32}})");
  write("bad-scene.json", R"({"model": {"uri": "sphere.glb"}, "lights": [{"type": "point", "intensity": -1}]})");
  write("no-views.json", R"({"views": []})");
  write("no-reference.json", R"({"views": [{"scene": "sphere.json"}]})");
  write("missing-reference.json", R"({"views": [{"scene": "sphere.json", "reference": "nowhere.exr"}]})");
  write("bad-scene-manifest.json", R"({"views": [{"scene": "bad-scene.json", "reference": "nowhere.exr"}]})");
  write("split.json", R"({"views": [{"scene": "sphere.json", "reference": "sphere.json", "split": "validation"}]})");
  write("opaque-manifest.json", R"({"views": [{"scene": "opaque.json", "reference": "r.exr"}]})");
  // A reference of the wrong size: a 32x32 EXR lucent renders itself.
  ASSERT_EQ(run("render " + asset("Box/Box.glb") + " -o " + path("r.exr") + " --width 32 --height 32").status, 0);
  write("two-names.json", R"({"views": [{"name": "a", "scene": "opaque.json", "reference": "r.exr"},
                                         {"name": "a", "scene": "opaque.json", "reference": "r.exr"}]})");
  write("escaping-name.json", R"({"views": [{"name": "../up", "scene": "sphere.json", "reference": "r.exr"}]})");
  write("compare-string.json", R"({"views": [{"scene": "opaque.json", "reference": "r.exr", "compare": "r.exr"}]})");
  write("wrong-size.json", R"({"views": [{"scene": "sphere.json", "reference": "r.exr"}]})");
  expectRefused("fit", {
                           {path("no-views.json"), "a fit manifest needs a non-empty array of views"},
                           {path("no-reference.json"), "/views/0: each view needs \"scene\" and \"reference\""},
                           {path("missing-reference.json"), "nowhere.exr"},
                           {path("bad-scene-manifest.json"), "bad-scene.json: /lights/0/intensity"},
                           {path("split.json"), "/views/0/split: must be \"train\" or \"test\""},
                           {path("wrong-size.json"), "r.exr: the image is 32x32, the scene's output 64x64"},
                           {path("opaque-manifest.json"), "the scene has no material override with a translucency object"},
                           {path("two-names.json"), "/views/1/name: 'a' names an earlier view too"},
                           {path("escaping-name.json"), "/views/0/name: must be a file name"},
                           {path("compare-string.json"), "/views/0/compare: must be an object"},
                           {path("nonexistent.json"), "nonexistent.json"},
                       });
}
