// End to end: `lucent render` over many inputs or a manifest in one process, as a thumbnail
// pipeline or a look-dev sweep runs it.
#include <OpenImageIO/imageio.h>

#include "cli_fixture.h"

namespace {

using namespace lucent::e2e;

std::string bytesOf(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

size_t filesIn(const fs::path& dir) {
  size_t n = 0;
  if (fs::exists(dir))
    for (const auto& e : fs::recursive_directory_iterator(dir)) n += e.is_regular_file();
  return n;
}

std::string sceneOf(const std::string& model, const std::string& rest = "") {
  return R"({"model": {"uri": ")" + model + R"("}, "output": {"width": 48, "height": 40})" + rest + "}";
}

TEST_F(Cli, ManyModelsEachToTheOutDirAndAFailureDoesNotStopTheRest) {
  const Result r = run("render " + asset("Box/Box.glb") + " " + path("missing.glb") + " " + asset("Suzanne/Suzanne.gltf") +
                       " --out-dir " + path("out") + " --width 64 --height 48");
  EXPECT_EQ(r.status, 2) << r.output;  // the one that failed had invalid input
  EXPECT_NE(r.output.find("missing.glb: cannot open file"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("2 of 3 images written"), std::string::npos) << r.output;
  EXPECT_EQ(filesIn(path("out")), 2u);
  auto in = OIIO::ImageInput::open(path("out/Suzanne.png"));
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().width, 64);
  EXPECT_EQ(in->spec().height, 48);
}

TEST_F(Cli, ABatchWritesTheSameBytesAsRendersAlone) {
  const std::string args = " --width 96 --height 64 --format png";
  ASSERT_EQ(run("render " + asset("Suzanne/Suzanne.gltf") + " -o " + path("alone.png") + args).status, 0);
  const Result r = run("render " + asset("Box/Box.glb") + " " + asset("Suzanne/Suzanne.gltf") + " " +
                       asset("StanfordBunny-5k/bunny.glb") + " --out-dir " + path("out") + args);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_FALSE(bytesOf(path("alone.png")).empty());
  EXPECT_EQ(bytesOf(path("out/Suzanne.png")), bytesOf(path("alone.png")));
}

TEST_F(Cli, ManifestLinesRenderToTheirOutputsAndAFailedLineIsNamed) {
  const std::string box = asset("Box/Box.glb");
  const std::string manifest = write("sweep.jsonl", R"({"output": "a.png", "scene": )" + sceneOf(box) + "}\n\n" +
                                                        R"({"output": "b/c.exr", "scene": )" + sceneOf(box, R"(, "camera": {"frame": {"azimuth": 90}})") + "}\n" +
                                                        R"({"output": "bad.png", "scene": )" + sceneOf(path("nowhere.glb")) + "}\n");
  const Result r = run("render --manifest " + manifest + " --out-dir " + path("out"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("sweep.jsonl:4: "), std::string::npos) << r.output;  // the blank line counts
  EXPECT_TRUE(fs::exists(path("out/a.png")));
  EXPECT_TRUE(fs::exists(path("out/b/c.exr")));
  EXPECT_EQ(filesIn(path("out")), 2u);
}

TEST_F(Cli, AManifestWithLinesThatAreNotJobsRendersNothing) {
  const std::string good = R"({"output": "a.png", "scene": )" + sceneOf(asset("Box/Box.glb")) + "}";
  const std::string typo = R"({"output": "t.png", "scene": {"model": {"uri": "x.glb"}, "camra": {}}})";
  const std::string sameAsGood = R"({"output": "./a.png", "scene": )" + sceneOf(asset("Box/Box.glb")) + "}";
  const std::string manifest = write("sweep.jsonl", good + "\n{\"output\": \"../escape.png\", \"scene\": {}}\n" + good +
                                                        "\nnot json\n{\"scene\": {}}\n" + typo + "\n" + sameAsGood + "\n" +
                                                        R"({"output": "/abs.png", "scene": {}})" + "\n");
  const Result r = run("render --manifest " + manifest + " --out-dir " + path("out"));
  EXPECT_EQ(r.status, 2) << r.output;
  for (const char* where : {"sweep.jsonl:2: /output: '../escape.png' must be a relative path inside --out-dir", "sweep.jsonl:3: /output",
                            "sweep.jsonl:4", "sweep.jsonl:5", "sweep.jsonl:6: /camra", "sweep.jsonl:7: /output: writes",
                            "sweep.jsonl:8: /output: '/abs.png' must be a relative path"})
    EXPECT_NE(r.output.find(where), std::string::npos) << where << "\n" << r.output;
  EXPECT_EQ(filesIn(path("out")), 0u);
}

TEST_F(Cli, BatchArgumentsThatCannotWorkAreRefusedFirst) {
  const std::string box = asset("Box/Box.glb");
  expectRefused("render", {
      {box + " " + box + " --out-dir " + path("out"), "as " + box + " does"},  // two images, one name
      {box + " " + asset("Suzanne/Suzanne.gltf") + " -o " + path("x.png"), "several inputs need --out-dir"},
      {box + " -o " + path("x.png") + " --out-dir " + path("out"), "names one image"},
      {"--manifest " + path("none.jsonl"), "needs --out-dir"},
      {box + " --out-dir " + path("out") + " --format tiff", "--format: tiff not in {png,jpeg,webp,exr}"},
  });
  EXPECT_EQ(filesIn(path("out")), 0u);
}

}  // namespace
