// The render service without HTTP: a request as the routes hand it over, through the pipeline
// and the caches, answered with the bytes, the media type and the caches' results. What is
// about sockets (limits on connections, deadlines, status codes) is tests/e2e/serve_test.cpp's.
#include <fstream>
#include <future>
#include <iterator>
#include <thread>

#include <gtest/gtest.h>

#include "core/error.h"
#include "scratch_directory.h"
#include "service/model_summary.h"
#include "service/render_service.h"

namespace lucent {
namespace {

std::vector<uint8_t> asset(const std::string& path) {
  std::ifstream in(std::string(LUCENT_ASSETS_DIR) + "/" + path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}
std::vector<uint8_t> bunny() { return asset("StanfordBunny-5k/bunny.glb"); }

ServiceRequest bareModel(std::multimap<std::string, std::string> query) {
  ServiceRequest r;
  r.bareModel = bunny();
  r.query = std::move(query);
  return r;
}

// A scene whose model is the request's bunny.glb, its material's translucency at `power`.
ServiceRequest translucentBunny(double power) {
  ServiceRequest r;
  r.sceneJson = R"({"model": {"uri": "bunny.glb"}, "output": {"width": 64, "height": 64}, "materials": [{"match": "*",
      "translucency": {"power": )" +
                std::to_string(power) + R"(, "thickness": {"bake": {"samples": 8, "resolution": 64}}}}]})";
  r.files.add("bunny.glb", bunny());
  return r;
}

// The error's pointer and message, "POINTER: MESSAGE".
std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.problems()[0].pointer + ": " + e.problems()[0].message;
  }
  return "(no error)";
}

class RenderServiceTest : public ::testing::Test {
 protected:
  test::ScratchDirectory scratch{"lucent-service"};
  RenderService service{optionsIn(scratch.path().string())};

  static ServiceOptions optionsIn(const std::string& dir) {
    ServiceOptions o;
    o.cacheDir = dir;
    o.validation = true;
    return o;
  }
  void TearDown() override {
    const std::vector<std::string> said = service.validationMessages();
    EXPECT_TRUE(said.empty()) << "Vulkan validation: " << (said.empty() ? "" : said.front());
  }
  double metric(const std::string& series) {
    const std::string text = service.metrics().prometheus(0);
    const size_t at = text.find("\n" + series + " ");
    return at == std::string::npos ? -1 : std::atof(text.c_str() + at + series.size() + 2);
  }
};

TEST_F(RenderServiceTest, ABakeIsTheMapOrTheModel) {
  const ServiceResponse map = service.bake(bareModel({{"samples", "8"}, {"resolution", "64"}}));
  EXPECT_EQ(map.contentType, "image/png");
  EXPECT_EQ(std::string(map.body.begin(), map.body.begin() + 4), "\x89PNG");
  EXPECT_EQ(map.cache.at("bake"), "miss");
  const ServiceResponse glb = service.bake(bareModel({{"samples", "8"}, {"resolution", "64"}, {"format", "glb"}}));
  EXPECT_EQ(glb.contentType, "model/gltf-binary");
  EXPECT_EQ(std::string(glb.body.begin(), glb.body.begin() + 4), "glTF");
  EXPECT_EQ(glb.cache.at("bake"), "hit") << "the second bake is the cache's";
}

// Each bake setting a query gives is held to the one table (bake_settings.h), and its errors name
// the parameter.
TEST_F(RenderServiceTest, ABakesQueryNamesTheParameterAtFault) {
  EXPECT_EQ(errorOf([&] {
              service.bake(bareModel({{"max-distance", "1e20"}}));
            }),
            "?max-distance: expects a number above 0 and at most 1e+15, got '1e20'")
      << "the schema's maximum";
  EXPECT_EQ(errorOf([&] {
              service.bake(bareModel({{"mean-free-path", "1,2"}}));
            }),
            "?mean-free-path: expects one number or three (R,G,B), each above 0 and at most 1e+15, got '1,2'");
  EXPECT_EQ(errorOf([&] {
              service.bake(bareModel({{"maxDistance", "1"}}));
            }),
            "?maxDistance: is the scene's name of the bake setting ?max-distance");
  EXPECT_EQ(errorOf([&] { service.bake(bareModel({{"format", "jpg"}})); }), "?format: expects png, exr or glb, got 'jpg'");
  EXPECT_EQ(errorOf([&] { service.bake(bareModel({{"material", "skin"}})); }), "?material: the model has no material named 'skin'");
}

TEST_F(RenderServiceTest, ANewTranslucencyIsAReshadeOfTheCachedModelBakeAndGbuffer) {
  const ServiceResponse first = service.render(translucentBunny(2));
  EXPECT_EQ(first.cache,
            (std::map<std::string, std::string>{
                {"bake", "miss"}, {"environment", "miss"}, {"gbuffer", "miss"}, {"gpu", "miss"}, {"model", "miss"}, {"shadows", "miss"}}));
  const ServiceResponse second = service.render(translucentBunny(6));
  // A new power is a re-shade: the G-buffer and the shadow maps are the first frame's.
  EXPECT_EQ(second.cache,
            (std::map<std::string, std::string>{
                {"bake", "reused"}, {"environment", "hit"}, {"gbuffer", "hit"}, {"gpu", "hit"}, {"model", "hit"}, {"shadows", "hit"}}));
  EXPECT_NE(first.body, second.body) << "a new power, a new image";
  EXPECT_EQ(metric(R"(lucent_cache_requests_total{cache="model",result="hit"})"), 1);
  EXPECT_EQ(metric(R"(lucent_cache_requests_total{cache="model",result="miss"})"), 1);
  EXPECT_EQ(metric(R"(lucent_cache_requests_total{cache="bake",result="miss"})"), 1);
  EXPECT_EQ(service.render(translucentBunny(6)).body, second.body) << "the same request twice: the same bytes";
}

// The stored model's answer lists its materials: what a scene may replace or remove, and what
// makes each one translucent or otherwise drawn apart.
TEST_F(RenderServiceTest, AStoredModelListsItsMaterials) {
  auto upload = [&](const std::string& name, const std::string& path) {
    auto stored = std::make_shared<StoredModel>(StoredModel{name, asset(path), {}});
    const ServiceResponse r = service.storeModel(stored);
    return nlohmann::json::parse(std::string(r.body.begin(), r.body.end()));
  };
  const nlohmann::json box = upload("BoxTextured.glb", "BoxTextured/BoxTextured.glb");
  EXPECT_EQ(box["materials"], nlohmann::json::parse(R"([{"index": 0, "name": "Texture", "textures": ["baseColorTexture"],
      "translucency": null, "extensions": [], "alphaMode": "OPAQUE"}])"));
  const nlohmann::json coat = upload("ClearCoatTest.glb", "ClearCoatTest/ClearCoatTest.glb");
  size_t coated = 0;
  for (const nlohmann::json& m : coat["materials"]) coated += m["extensions"].dump().find("KHR_materials_clearcoat") != std::string::npos;
  EXPECT_GT(coated, 0u) << coat["materials"].dump();
  Material volume;
  volume.volume = VolumeThickness{};
  EXPECT_EQ(materialSummary(volume, 3)["translucency"], "KHR_materials_volume");
}

// A job's stages in order, baking with the fraction of its rays, as a client polling it sees them.
TEST_F(RenderServiceTest, AJobToldItsStagesInOrder) {
  ServiceRequest request = translucentBunny(4);
  request.sceneJson = R"({"model": {"uri": "bunny.glb"}, "output": {"width": 64, "height": 64}, "materials": [{"match": "*",
      "translucency": {"thickness": {"bake": {"samples": 256, "resolution": 256}}}}]})";
  JobProgress progress;
  std::vector<std::string> seen;
  auto done = std::async(std::launch::async, [&] { return service.render(request, Cancellation::none(), progress); });
  while (done.wait_for(std::chrono::milliseconds(1)) != std::future_status::ready) {
    const nlohmann::json now = progress.json();
    if (seen.empty() || seen.back() != now["stage"]) seen.push_back(now["stage"]);
    if (now["stage"] == "baking") {
      EXPECT_EQ(now["material"], "'base'") << now.dump();
      EXPECT_GE(now["fraction"].get<double>(), 0.0);
      EXPECT_LE(now["fraction"].get<double>(), 1.0);
    }
  }
  done.get();
  seen.push_back(progress.json()["stage"]);
  const std::vector<std::string> order = {"queued", "loading", "baking", "drawing", "encoding"};
  for (size_t i = 1; i < seen.size(); ++i)
    EXPECT_LE(std::find(order.begin(), order.end(), seen[i - 1]) - order.begin(),
              std::find(order.begin(), order.end(), seen[i]) - order.begin())
        << seen[i - 1] << " before " << seen[i];
  EXPECT_NE(std::find(seen.begin(), seen.end(), "baking"), seen.end()) << "a 256-ray bake of 256^2 texels is seen baking";
  EXPECT_EQ(seen.back(), "encoding");
  progress.finish(200);
  EXPECT_EQ(progress.json()["status"], 200);
}

TEST(JobBoard, KeepsTheLatestJobsByName) {
  JobBoard board;
  const auto first = board.open("a");
  EXPECT_EQ(board.find("a"), first);
  const auto again = board.open("a");
  EXPECT_EQ(board.find("a"), again) << "a new job of a name replaces the old";
  for (size_t i = 0; i < JobBoard::kKeptJobs; ++i) board.open("job-" + std::to_string(i));
  EXPECT_EQ(board.find("a"), nullptr) << "the oldest goes";
  EXPECT_NE(board.find("job-0"), nullptr);
  EXPECT_EQ(board.find("b"), nullptr);
  EXPECT_TRUE(isJobId("page-12_ab"));
  for (const char* bad : {"", "a.b", "a b", "ü", "../x"}) EXPECT_FALSE(isJobId(bad)) << bad;
  EXPECT_FALSE(isJobId(std::string(65, 'a')));
  EXPECT_TRUE(isJobId(std::string(64, 'a')));
}

}  // namespace
}  // namespace lucent
