// End to end: `lucent render` over many inputs or a manifest in one process, as a thumbnail
// pipeline or a look-dev sweep runs it.
#include <OpenImageIO/imageio.h>

#include <map>

#include <nlohmann/json.hpp>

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
  const Result r = run("render " + asset("Box/Box.glb") + " " + path("missing.glb") + " " + asset("Suzanne/Suzanne.gltf") + " --out-dir " +
                       path("out") + " --width 64 --height 48");
  EXPECT_EQ(r.status, 2) << r.output;  // the one that failed had invalid input
  EXPECT_NE(r.output.find("missing.glb: no such file"), std::string::npos) << r.output;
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
  const Result r = run("render " + asset("Box/Box.glb") + " " + asset("Suzanne/Suzanne.gltf") + " " + asset("StanfordBunny-5k/bunny.glb") +
                       " --out-dir " + path("out") + args);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_FALSE(bytesOf(path("alone.png")).empty());
  EXPECT_EQ(bytesOf(path("out/Suzanne.png")), bytesOf(path("alone.png")));
}

TEST_F(Cli, ManifestLinesRenderToTheirOutputsAndAFailedLineIsNamed) {
  const std::string box = asset("Box/Box.glb");
  const std::string manifest =
      write("sweep.jsonl", R"({"output": "a.png", "scene": )" + sceneOf(box) + "}\n\n" + R"({"output": "b/c.exr", "scene": )" +
                               sceneOf(box, R"(, "camera": {"frame": {"azimuth": 90}})") + "}\n" + R"({"output": "bad.png", "scene": )" +
                               sceneOf(path("nowhere.glb")) + "}\n");
  const Result r = run("render --manifest " + manifest + " --out-dir " + path("out"));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("sweep.jsonl:4: "), std::string::npos) << r.output;  // the blank line counts
  EXPECT_TRUE(fs::exists(path("out/a.png")));
  EXPECT_TRUE(fs::exists(path("out/b/c.exr")));
  EXPECT_EQ(filesIn(path("out")), 3u);  // and the report
  EXPECT_NE(bytesOf(path("out/lucent-report-0-of-1.jsonl")).find(R"("job":")" + manifest + R"(:4","output")"), std::string::npos);
}

// The lines of each report, as JSON.
std::vector<nlohmann::json> reportLines(const std::string& file) {
  std::vector<nlohmann::json> lines;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

// --shard I/N (or a Slurm job array's task) renders the lines whose index is I modulo N: the
// N tasks together render every line once, each reports its lines, and a failed line is in
// the report of the task that had it.
// issue 29: a batch repeated a model's warnings for every manifest line that rendered it.
TEST_F(Cli, AModelsWarningsAreSaidOnceInABatch) {
  // Box with an extension lucent does not draw on its material, beside its buffer.
  nlohmann::json box = nlohmann::json::parse(bytesOf(asset("Box/glTF/Box.gltf")));
  box["materials"][0]["extensions"]["KHR_materials_dispersion"] = {{"dispersion", 1}};
  write("Box0.bin", bytesOf(asset("Box/glTF/Box0.bin")));
  const std::string model = write("box.gltf", box.dump());
  std::string lines;
  for (int i = 0; i < 3; ++i) lines += R"({"output": "s)" + std::to_string(i) + R"(.png", "scene": )" + sceneOf(model) + "}\n";
  const Result r = run("render --manifest " + write("sweep.jsonl", lines) + " --out-dir " + path("out"));
  ASSERT_EQ(r.status, 0) << r.output;
  size_t said = 0;
  for (size_t at = r.output.find("KHR_materials_dispersion is not drawn"); at != std::string::npos;
       at = r.output.find("KHR_materials_dispersion is not drawn", at + 1))
    ++said;
  EXPECT_EQ(said, 1u) << r.output;
}

TEST_F(Cli, ShardsOfAManifestRenderEveryLineOnceAndReportIt) {
  const std::string box = asset("Box/Box.glb");
  std::string lines;
  for (int i = 0; i < 7; ++i)
    lines += R"({"output": "o)" + std::to_string(i) + R"(.png", "scene": )" + sceneOf(i == 4 ? path("nowhere.glb") : box) + "}\n";
  const std::string manifest = write("sweep.jsonl", lines);
  std::map<std::string, std::string> statusOf;
  for (int shard = 0; shard < 3; ++shard) {
    const Result r = run("render --manifest " + manifest + " --out-dir " + path("out") + " --shard " + std::to_string(shard) + "/3");
    EXPECT_EQ(r.status, shard == 1 ? 2 : 0) << r.output;  // line 5 (index 4) is shard 1's
    EXPECT_NE(r.output.find("shard " + std::to_string(shard) + "/3: "), std::string::npos) << r.output;
    for (const nlohmann::json& line : reportLines(path("out/lucent-report-" + std::to_string(shard) + "-of-3.jsonl")))
      EXPECT_TRUE(statusOf.emplace(line["output"], line["status"]).second) << line.dump() << " is in two reports";
  }
  ASSERT_EQ(statusOf.size(), 7u);
  for (int i = 0; i < 7; ++i) {
    const std::string output = path("out/o" + std::to_string(i) + ".png");
    EXPECT_EQ(statusOf[output], i == 4 ? "invalid" : "written") << output;
    EXPECT_EQ(fs::exists(output), i != 4) << output;
  }
  // Slurm's array variables name the same shard: task 5 of an array 4..6 is shard 1/3.
  const Result slurm = shell("SLURM_ARRAY_TASK_ID=5 SLURM_ARRAY_TASK_MIN=4 SLURM_ARRAY_TASK_COUNT=3 " + std::string(LUCENT_BINARY) +
                             " render --manifest " + manifest + " --out-dir " + path("slurm"));
  EXPECT_NE(slurm.output.find("shard 1/3: 1 of 2 images written"), std::string::npos) << slurm.output;
  EXPECT_TRUE(fs::exists(path("slurm/o1.png")));
  EXPECT_FALSE(fs::exists(path("slurm/o3.png"))) << "shard 0's";
  expectRefused("render",
                {
                    {"--manifest " + manifest + " --out-dir " + path("x") + " --shard 3/3", "--shard: shard 3/3 is not one of N shards"},
                    {"--manifest " + manifest + " --out-dir " + path("x") + " --shard 2", "--shard: expects I/N"},
                    {box + " -o " + path("x.png") + " --shard 0/2", "--shard: shares out a manifest's lines"},
                });
}

TEST_F(Cli, AManifestWithLinesThatAreNotJobsRendersNothing) {
  const std::string good = R"({"output": "a.png", "scene": )" + sceneOf(asset("Box/Box.glb")) + "}";
  const std::string typo = R"({"output": "t.png", "scene": {"model": {"uri": "x.glb"}, "camra": {}}})";
  const std::string sameAsGood = R"({"output": "./a.png", "scene": )" + sceneOf(asset("Box/Box.glb")) + "}";
  const std::string manifest =
      write("sweep.jsonl", good + "\n{\"output\": \"../escape.png\", \"scene\": {}}\n" + good + "\nnot json\n{\"scene\": {}}\n" + typo +
                               "\n" + sameAsGood + "\n" + R"({"output": "/abs.png", "scene": {}})" + "\n");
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
