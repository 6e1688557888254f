// `lucent serve` through a real HTTP client on loopback: every route and request form of
// interfaces.md, every status code, hostile input, load, shutdown and the caches.
#include <atomic>
#include <functional>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <regex>
#include <set>

#include <OpenImageIO/imageio.h>
#include <openssl/evp.h>
#include <nlohmann/json.hpp>

#include "budget_scale.h"
#include "cli_fixture.h"
#include "redis_server.h"
#include "scratch_directory.h"
#include "server_process.h"

namespace {

using namespace lucent::e2e;
using lucent::test::budget;
using lucent::test::kBudgetScale;
using json = nlohmann::json;

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string asset(const std::string& rel) { return std::string(LUCENT_ASSETS_DIR) + "/" + rel; }
const std::string kBunny = asset("StanfordBunny-5k/bunny.glb");

bool isPng(const std::string& body) { return body.size() > 8 && body.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0; }

// The value of one metric line (not its HELP or TYPE comment), or -1.
double metric(const std::string& text, const std::string& series) {
  const size_t at = text.find("\n" + series + " ");
  return at == std::string::npos ? -1 : std::atof(text.c_str() + at + series.size() + 2);
}

double secondsSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

json problemOf(const httplib::Result& r) {
  EXPECT_EQ(r->get_header_value("Content-Type"), "application/problem+json");
  return json::parse(r->body);
}

std::string sceneFor(const std::string& modelUri, const std::string& rest = "") {
  return R"({"model": {"uri": ")" + modelUri + R"("}, "output": {"width": 96, "height": 96})" + rest + "}";
}

httplib::MultipartFormDataItems multipart(const std::string& scene, const std::vector<std::pair<std::string, std::string>>& files) {
  httplib::MultipartFormDataItems items = {{"scene", scene, "", "application/json"}};
  for (const auto& [name, path] : files) items.push_back({name, fileBytes(path), name, "application/octet-stream"});
  return items;
}

class Serve : public Cli {
 protected:
  void SetUp() override {
    Cli::SetUp();
    server = std::make_unique<ServerProcess>(flags(), path("cache"));
    ASSERT_GT(server->port(), 0) << "the server did not start";
  }
  void TearDown() override {
    if (server && server->pid() > 0) {
      EXPECT_EQ(server->terminate(), 0) << server->log();
    }
    server.reset();
    Cli::TearDown();
  }
  virtual std::vector<std::string> flags() const { return {"--workers", "2", "--queue", "4"}; }
  httplib::Result postGlb(const std::string& glbPath, const std::string& query = "?width=64&height=64",
                          const std::string& route = "/v1/render") {
    return server->client().Post((route + query).c_str(), fileBytes(glbPath), "model/gltf-binary");
  }
  std::string metrics() { return server->client().Get("/metrics")->body; }
  std::unique_ptr<ServerProcess> server;
};

TEST_F(Serve, HealthReadinessSchemaAndMetrics) {
  auto c = server->client();
  EXPECT_EQ(c.Get("/healthz")->status, 200);
  EXPECT_EQ(c.Get("/readyz")->status, 200);
  auto schema = c.Get("/v1/schema");
  ASSERT_EQ(schema->status, 200);
  EXPECT_EQ(json::parse(schema->body), json::parse(fileBytes(LUCENT_SOURCE_DIR "/schemas/scene.schema.json")));
  auto missing = c.Get("/v2/nothing");
  EXPECT_EQ(missing->status, 404);
  EXPECT_EQ(problemOf(missing)["status"], 404);
  const std::string m = metrics();
  EXPECT_NE(m.find("# TYPE lucent_requests_total counter"), std::string::npos);
  EXPECT_NE(m.find("lucent_requests_total{route=\"/healthz\",status=\"200\"} 1"), std::string::npos) << m;
  EXPECT_NE(m.find("lucent_queue_depth 0"), std::string::npos);
  // Made-up paths share one series (issue 24: a label per path grew /metrics without bound).
  for (int i = 0; i < 20; ++i) c.Get(("/made-up/" + std::to_string(i)).c_str());
  const std::string after = metrics();
  EXPECT_EQ(after.find("/made-up/"), std::string::npos);
  EXPECT_NE(after.find("lucent_requests_total{route=\"unrouted\",status=\"404\"} 21"), std::string::npos) << after;
}

TEST_F(Serve, EachRequestFormRendersWithServerTiming) {
  auto glb = postGlb(kBunny, "?width=80&height=60&format=png");
  ASSERT_EQ(glb->status, 200) << glb->body;
  EXPECT_EQ(glb->get_header_value("Content-Type"), "image/png");
  EXPECT_TRUE(isPng(glb->body));
  const std::string timing = glb->get_header_value("Server-Timing");
  for (const char* stage : {"parse;dur=", "bake;dur=", "upload;dur=", "render;dur=", "encode;dur="})
    EXPECT_NE(timing.find(stage), std::string::npos) << timing;

  auto exr = postGlb(kBunny, "?width=32&height=32&format=exr");
  ASSERT_EQ(exr->status, 200);
  EXPECT_EQ(exr->get_header_value("Content-Type"), "image/x-exr");

  auto c = server->client();
  auto parts = c.Post("/v1/render",
                      multipart(sceneFor("bunny.glb", R"(, "materials": [{"match": "*", "translucency": {"thickness": {"value": 0.4}}}])"),
                                {{"bunny.glb", kBunny}}));
  ASSERT_EQ(parts->status, 200) << parts->body;
  EXPECT_TRUE(isPng(parts->body));

  // A .gltf with its .bin and texture as separate parts.
  const std::string dir = asset("BoxTextured/glTF/");
  auto gltf = c.Post("/v1/render", multipart(sceneFor("BoxTextured.gltf"), {{"BoxTextured.gltf", dir + "BoxTextured.gltf"},
                                                                            {"BoxTextured0.bin", dir + "BoxTextured0.bin"},
                                                                            {"CesiumLogoFlat.png", dir + "CesiumLogoFlat.png"}}));
  ASSERT_EQ(gltf->status, 200) << gltf->body;

  // Compressed geometry: a Draco .gltf with its .bin, and a meshopt GLB.
  const std::string draco = asset("Box/glTF-Draco/");
  auto dracoBox = c.Post("/v1/render", multipart(sceneFor("Box.gltf"), {{"Box.gltf", draco + "Box.gltf"}, {"Box.bin", draco + "Box.bin"}}));
  ASSERT_EQ(dracoBox->status, 200) << dracoBox->body;
  auto meshopt = postGlb(asset("StanfordBunny-144k/bunny-144k-meshopt.glb"), "?width=64&height=64");
  ASSERT_EQ(meshopt->status, 200) << meshopt->body;

  // JSON with the model as a data: URI.
  const std::string glbBytes = fileBytes(kBunny);
  std::string base64(4 * ((glbBytes.size() + 2) / 3), '\0');
  EVP_EncodeBlock(reinterpret_cast<unsigned char*>(base64.data()), reinterpret_cast<const unsigned char*>(glbBytes.data()),
                  static_cast<int>(glbBytes.size()));
  const std::string dataUri = "data:model/gltf-binary;base64," + base64;
  auto inline_ = c.Post("/v1/render", sceneFor(dataUri), "application/json");
  ASSERT_EQ(inline_->status, 200) << inline_->body;
  EXPECT_TRUE(isPng(inline_->body));
}

// ?views=N: a turntable in one response, a contact sheet of the N views (the default) or an
// animated WebP; views-as=images is refused (a response is one file), as is an animation in PNG.
TEST_F(Serve, ATurntableIsOneSheetOrOneAnimation) {
  auto sheet = postGlb(kBunny, "?width=40&height=30&views=4");
  ASSERT_EQ(sheet->status, 200) << sheet->body;
  ASSERT_TRUE(isPng(sheet->body));
  auto bigEndian = [&](size_t at) {
    uint32_t v = 0;
    for (size_t i = 0; i < 4; ++i) v = v << 8 | static_cast<unsigned char>(sheet->body[at + i]);
    return v;
  };
  EXPECT_EQ(bigEndian(16), 80u);  // IHDR: two views a row, two rows
  EXPECT_EQ(bigEndian(20), 60u);
  auto animation = postGlb(kBunny, "?width=40&height=30&format=webp&views=3&views-as=animation");
  ASSERT_EQ(animation->status, 200) << animation->body;
  EXPECT_EQ(animation->get_header_value("Content-Type"), "image/webp");
  const std::string& webp = animation->body;
  EXPECT_NE(webp.find("ANIM"), std::string::npos);
  size_t frames = 0;
  for (size_t at = webp.find("ANMF"); at != std::string::npos; at = webp.find("ANMF", at + 4)) ++frames;
  EXPECT_EQ(frames, 3u);
  auto images = postGlb(kBunny, "?views=2&views-as=images");
  EXPECT_EQ(images->status, 400);
  EXPECT_EQ(problemOf(images)["errors"][0]["pointer"], "?views-as");
  auto png = postGlb(kBunny, "?views=2&views-as=animation");
  EXPECT_EQ(png->status, 400);
  EXPECT_NE(png->body.find("an animation is an animated WebP, not png"), std::string::npos) << png->body;
}

TEST_F(Serve, EveryStatusCodeWithItsProblem) {
  auto c = server->client();
  // 400 with the pointers of the scene validation, all of them.
  auto bad = c.Post("/v1/render", R"({"model": {"uri": "m.glb"}, "lights": [{"type": "point", "intensity": -1}], "output": {"width": 0}})",
                    "application/json");
  ASSERT_EQ(bad->status, 400);
  const json p = problemOf(bad);
  EXPECT_EQ(p["status"], 400);
  EXPECT_TRUE(p.contains("type") && p.contains("title") && p.contains("detail"));
  std::set<std::string> pointers;
  for (const json& e : p["errors"]) pointers.insert(e["pointer"]);
  EXPECT_TRUE(pointers.count("/lights/0/intensity")) << p.dump();
  EXPECT_TRUE(pointers.count("/output/width")) << p.dump();
  // 400 for JSON that cannot be read: the pointer of the value, its line and column (issue 13, item 3).
  auto unreadable = c.Post("/v1/render", "{\"model\": {\"uri\": \"m.glb\"},\n \"lights\": [{\"intensity\": 1e999}]}", "application/json");
  ASSERT_EQ(unreadable->status, 400) << unreadable->body;
  EXPECT_EQ(problemOf(unreadable)["errors"][0]["pointer"], "/lights/0/intensity") << unreadable->body;
  EXPECT_NE(problemOf(unreadable)["errors"][0]["message"].get<std::string>().find("line 2, column 27"), std::string::npos)
      << unreadable->body;
  // 415
  EXPECT_EQ(c.Post("/v1/render", "hello", "text/plain")->status, 415);
  // 422: well-formed, but several materials cannot be one map.
  // 413: a bake past the ray budget (8192^2 texels x 65536 rays) is refused, not run for hours.
  auto huge = c.Post("/v1/render", multipart(sceneFor("bunny.glb", R"(, "materials": [{"match": "*", "translucency":
                     {"thickness": {"bake": {"samples": 65536, "resolution": 8192}}}}])"),
                                             {{"bunny.glb", kBunny}}));
  EXPECT_EQ(huge->status, 413) << huge->body;
  EXPECT_EQ(problemOf(huge)["errors"][0]["pointer"], "/materials/0/translucency/thickness/bake/samples");
  auto several = postGlb(asset("CesiumMilkTruck/CesiumMilkTruck.glb"), "?samples=2&resolution=16", "/v1/bake");
  EXPECT_EQ(several->status, 422) << several->body;
  EXPECT_EQ(problemOf(several)["errors"][0]["pointer"], "?material");
}

TEST_F(Serve, TheSameSceneGivesTheSameErrorsAsValidate) {
  const std::string scene = R"({"model": {"uri": "bunny.glb"}, "camera": {"position": [1, 1, 1], "target": [1, 1, 1]},
    "lights": [{"type": "spot", "innerConeAngle": 50, "outerConeAngle": 40}], "materials": [{"match": {"name": "nosuch"}}]})";
  const std::string file = write("bad.json", scene);
  fs::copy_file(kBunny, path("bunny.glb"));
  const Result cli = run("validate " + file);
  EXPECT_EQ(cli.status, 2);
  auto http = server->client().Post("/v1/render", multipart(scene, {{"bunny.glb", kBunny}}));
  ASSERT_EQ(http->status, 400) << http->body;
  size_t matched = 0;
  const json problem = problemOf(http);
  for (const json& e : problem["errors"]) {
    EXPECT_NE(cli.output.find(e["pointer"].get<std::string>() + ": " + e["message"].get<std::string>()), std::string::npos)
        << e.dump() << "\n"
        << cli.output;
    ++matched;
  }
  EXPECT_GE(matched, 1u);
}

TEST_F(Serve, HostileInputIsRefusedAndTheServerStaysHealthy) {
  auto c = server->client();
  for (const std::string uri :
       {"/etc/passwd", "../secret.glb", "file:///etc/passwd", "http://example.com/m.glb", "sub/../../x.glb", "C:\\\\windows\\\\m.glb"}) {
    auto r = c.Post("/v1/render", sceneFor(uri), "application/json");
    EXPECT_EQ(r->status, 400) << uri << " " << r->body;
    EXPECT_EQ(problemOf(r)["errors"][0]["pointer"], "/model/uri") << uri;
  }
  // A glTF whose buffer reaches outside the request.
  const std::string escaping = R"({"asset": {"version": "2.0"}, "buffers": [{"byteLength": 36, "uri": "../../etc/passwd"}]})";
  httplib::MultipartFormDataItems items = {{"scene", sceneFor("m.gltf"), "", "application/json"}, {"m.gltf", escaping, "m.gltf", ""}};
  auto r = c.Post("/v1/render", items);
  EXPECT_EQ(r->status, 400) << r->body;
  // Truncated and random GLBs.
  const std::string glb = fileBytes(kBunny);
  EXPECT_EQ(c.Post("/v1/render", glb.substr(0, glb.size() / 2), "model/gltf-binary")->status, 400);
  std::string noise(4096, '\0');
  for (size_t i = 0; i < noise.size(); ++i) noise[i] = static_cast<char>((i * 2654435761u) >> 13);
  EXPECT_EQ(c.Post("/v1/render", "glTF" + noise, "model/gltf-binary")->status, 400);
  EXPECT_EQ(c.Post("/v1/render", noise, "model/gltf-binary")->status, 400);
  // Invalid UTF-8 in the glTF JSON, quoted back in the error: still a problem+json 400.
  std::string badUtf8 = glb;
  const size_t name = badUtf8.find("\"name\"");
  ASSERT_NE(name, std::string::npos);
  badUtf8[name + 1] = '\xff';
  auto quoted = c.Post("/v1/render", badUtf8, "model/gltf-binary");
  EXPECT_EQ(quoted->status, 400) << quoted->body;
  EXPECT_NO_THROW(json::parse(quoted->body));
  EXPECT_EQ(c.Get("/%FF%FE")->status, 404);  // and in the logged route
  // A PNG bomb: 67 bytes that claim 100000 x 100000 pixels, as a thickness texture.
  std::string bomb = fileBytes(asset("BoxTextured/glTF/CesiumLogoFlat.png")).substr(0, 33);
  auto be32 = [](uint32_t v) { return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)}; };
  bomb.replace(16, 8, be32(100000) + be32(100000));
  items = {{"scene", sceneFor("bunny.glb", R"(, "materials": [{"match": "*", "translucency": {"thickness": {"texture": "bomb.png"}}}])"),
            "", ""},
           {"bunny.glb", glb, "bunny.glb", ""},
           {"bomb.png", bomb, "bomb.png", "image/png"}};
  r = c.Post("/v1/render", items);
  EXPECT_EQ(r->status, 413) << r->body;
  // Deep JSON, too many parts.
  EXPECT_EQ(c.Post("/v1/render", std::string(200, '[') + std::string(200, ']'), "application/json")->status, 413);
  for (int parts : {100, 3000}) {  // over --max-parts (64); over what cpp-httplib parses at all (1024)
    httplib::MultipartFormDataItems many = {{"scene", sceneFor("bunny.glb"), "", ""}};
    for (int i = 0; i < parts; ++i) many.push_back({"f" + std::to_string(i), "x", "f" + std::to_string(i), ""});
    auto refused = c.Post("/v1/render", many);
    EXPECT_EQ(refused->status, parts == 100 ? 413 : 400) << parts;
    EXPECT_EQ(problemOf(refused)["status"], refused->status);
  }
  // Not uploaded: the server never looks on its own disk.
  r = c.Post("/v1/render", multipart(sceneFor("bunny.glb"), {}));
  EXPECT_EQ(r->status, 400);
  EXPECT_NE(r->body.find("not uploaded"), std::string::npos) << r->body;

  EXPECT_EQ(c.Get("/healthz")->status, 200);
  EXPECT_EQ(postGlb(kBunny)->status, 200);
}

// An environment is an uploaded part like the model: lit with on the first request, kept for
// the next, and a part that is not an environment is a 400 naming it.
TEST_F(Serve, AnUploadedEnvironmentLightsTheModelAndIsKept) {
  const std::string sky = path("sky.hdr");
  {
    auto out = OIIO::ImageOutput::create(sky);
    ASSERT_TRUE(out);
    const std::vector<float> texels(16 * 8 * 3, 0.7f);
    ASSERT_TRUE(out->open(sky, OIIO::ImageSpec(16, 8, 3, OIIO::TypeDesc::FLOAT)) && out->write_image(OIIO::TypeDesc::FLOAT, texels.data()));
    out->close();
  }
  auto c = server->client();
  const std::string scene = sceneFor("bunny.glb", R"(, "environment": {"uri": "sky.hdr", "rotation": 30})");
  auto first = c.Post("/v1/render", multipart(scene, {{"bunny.glb", kBunny}, {"sky.hdr", sky}}));
  ASSERT_EQ(first->status, 200) << first->body;
  EXPECT_NE(first->get_header_value("X-Lucent-Cache").find("environment=miss"), std::string::npos)
      << first->get_header_value("X-Lucent-Cache");
  auto second = c.Post("/v1/render", multipart(scene, {{"bunny.glb", kBunny}, {"sky.hdr", sky}}));
  ASSERT_EQ(second->status, 200) << second->body;
  EXPECT_NE(second->get_header_value("X-Lucent-Cache").find("environment=hit"), std::string::npos)
      << second->get_header_value("X-Lucent-Cache");
  EXPECT_EQ(first->body, second->body);
  auto bad = c.Post("/v1/render", multipart(scene, {{"bunny.glb", kBunny}, {"sky.hdr", kBunny}}));
  ASSERT_EQ(bad->status, 400) << bad->body;
  EXPECT_NE(problemOf(bad).dump().find("sky.hdr"), std::string::npos) << bad->body;
}

// X-Lucent-Cache names each cache's result (tests/server/render_service_test.cpp checks the
// results themselves, without HTTP).
TEST_F(Serve, XLucentCacheNamesEachCachesResult) {
  auto c = server->client();
  const std::string scene = sceneFor(
      "bunny.glb", R"(, "materials": [{"match": "*", "translucency": {"thickness": {"bake": {"samples": 8, "resolution": 64}}}}])");
  auto first = c.Post("/v1/render", multipart(scene, {{"bunny.glb", kBunny}}));
  ASSERT_EQ(first->status, 200) << first->body;
  EXPECT_EQ(first->get_header_value("X-Lucent-Cache"), "bake=miss, environment=miss, gbuffer=miss, gpu=miss, model=miss, shadows=miss");
  auto map = postGlb(kBunny, "?samples=8&resolution=64", "/v1/bake");
  ASSERT_EQ(map->status, 200) << map->body;
  EXPECT_EQ(map->get_header_value("Content-Type"), "image/png");
  EXPECT_EQ(map->get_header_value("X-Lucent-Cache"), "bake=hit, model=hit") << "the render's bake, of the model it parsed";
}

TEST_F(Serve, ConcurrentRequestsForOneBakeRunItOnce) {
  const std::string scene = sceneFor(
      "bunny.glb", R"(, "materials": [{"match": "*", "translucency": {"thickness": {"bake": {"samples": 32, "resolution": 128}}}}])");
  std::vector<std::thread> clients;
  std::atomic<int> ok{0};
  for (int i = 0; i < 2; ++i)
    clients.emplace_back([&] { ok += server->client().Post("/v1/render", multipart(scene, {{"bunny.glb", kBunny}}))->status == 200; });
  for (auto& t : clients) t.join();
  EXPECT_EQ(ok, 2);
  EXPECT_EQ(metric(metrics(), R"(lucent_cache_requests_total{cache="bake",result="miss"})"), 1);
}

TEST_F(Serve, UnderLoadEveryResponseIsAnImageOrA503AndMemoryStaysFlat) {
  const std::string reference = postGlb(kBunny)->body;
  ASSERT_TRUE(isPng(reference));
  auto round = [&](int clients, int each, std::atomic<int>& images, std::atomic<int>& busy, std::atomic<int>& other) {
    std::vector<std::thread> threads;
    for (int i = 0; i < clients; ++i) {
      threads.emplace_back([&] {
        auto c = server->client();
        for (int k = 0; k < each; ++k) {
          auto r = c.Post("/v1/render?width=64&height=64", fileBytes(kBunny), "model/gltf-binary");
          if (r && r->status == 200 && r->body == reference)
            ++images;
          else if (r && r->status == 503 && r->has_header("Retry-After"))
            ++busy;
          else
            ++other;
        }
      });
    }
    for (auto& t : threads) t.join();
  };
  std::atomic<int> images{0}, busy{0}, other{0};
  round(12, 3, images, busy, other);  // warm-up
  const long warm = server->residentKb();
  round(12, 6, images, busy, other);
  const long after = server->residentKb();
  EXPECT_EQ(other, 0) << "a connection error or a wrong answer";
  EXPECT_EQ(images + busy, 12 * 9);
  EXPECT_GT(images, 0);
  EXPECT_LT(after, warm * 1.25 + 20000) << "resident memory grew from " << warm << " kB to " << after << " kB";
  EXPECT_EQ(server->client().Get("/readyz")->status, 200);
}

TEST_F(Serve, SigtermLetsTheRenderInFlightFinish) {
  int status = 0;
  std::string body;
  std::thread client([&] {
    auto r = postGlb(asset("StanfordBunny-144k/bunny-144k.glb"), "?width=1024&height=1024");
    if (r) status = r->status, body = r->body;
  });
  // Wait until the render is running.
  for (int i = 0; i < 1000 && metric(metrics(), "lucent_renders_in_flight") < 1; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_EQ(server->terminate(), 0) << server->log();
  client.join();
  EXPECT_EQ(status, 200) << "0: the connection was dropped";
  EXPECT_TRUE(isPng(body));
}

TEST_F(Serve, OneJsonLogLinePerRequestWithoutTheBody) {
  auto c = server->client();
  postGlb(kBunny);
  c.Get("/healthz");
  ASSERT_EQ(server->terminate(), 0);
  const std::string log = server->log();
  std::stringstream lines(log);
  std::string line;
  int requests = 0;
  while (std::getline(lines, line)) {
    if (line.empty() || line[0] != '{') continue;
    const json j = json::parse(line);
    ++requests;
    for (const char* key : {"id", "route", "status", "bytesIn", "bytesOut"}) EXPECT_TRUE(j.contains(key)) << line;
    if (j["route"] == "/v1/render") {
      EXPECT_TRUE(j["ms"].contains("render")) << line;
      EXPECT_EQ(j["cache"]["model"], "miss") << line;
    }
  }
  EXPECT_EQ(requests, 2) << log;
  EXPECT_EQ(log.find("glTF"), std::string::npos) << "the body is never logged";
}

// Limits set by flags, each provoking its status once.
class ServeWithLimits : public Serve {
 protected:
  std::vector<std::string> flags() const override {
    return {"--workers",    "1",    "--queue",         "0",    "--max-body-bytes", "200000",
            "--max-pixels", "5000", "--max-triangles", "5000", "--deadline-ms",    "15000"};
  }
};

TEST_F(ServeWithLimits, BodyPixelsAndAFullQueue) {
  auto big = postGlb(asset("StanfordBunny-144k/bunny-144k.glb"));
  EXPECT_EQ(big->status, 413);
  EXPECT_EQ(problemOf(big)["status"], 413);
  auto pixels = postGlb(asset("Box/Box.glb"), "?width=100&height=100");
  EXPECT_EQ(pixels->status, 413);
  EXPECT_EQ(problemOf(pixels)["errors"][0]["pointer"], "/output");
  auto triangles = postGlb(kBunny);  // 5,696 triangles
  EXPECT_EQ(triangles->status, 413) << triangles->body;
  EXPECT_NE(triangles->body.find("5000 triangles"), std::string::npos) << triangles->body;
  // One worker, no queue: while it bakes (a few seconds of rays), the next request gets 503 at once.
  int slowStatus = 0;
  std::thread slow(
      [&] { slowStatus = postGlb(asset("BoxTextured/BoxTextured.glb"), "?resolution=512&samples=256&mode=texture", "/v1/bake")->status; });
  for (int i = 0; i < 1000 && metric(metrics(), "lucent_renders_in_flight") < 1; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  auto refused = postGlb(asset("Box/Box.glb"), "?width=8&height=8");
  auto ready = server->client().Get("/readyz");
  slow.join();
  EXPECT_EQ(slowStatus, 200);
  EXPECT_EQ(ready->status, 503) << "not ready while the queue is full";
  EXPECT_EQ(server->client().Get("/readyz")->status, 200);
  EXPECT_EQ(refused->status, 503);
  EXPECT_EQ(refused->get_header_value("Retry-After"), "1");
}

class ServeWithDeadline : public Serve {
 protected:
  std::vector<std::string> flags() const override { return {"--deadline-ms", "1"}; }
};

TEST_F(ServeWithDeadline, PastTheDeadlineIs504) {
  auto r = postGlb(asset("StanfordBunny-144k/bunny-144k.glb"), "?width=512&height=512");
  EXPECT_EQ(r->status, 504) << r->body;
  EXPECT_EQ(problemOf(r)["status"], 504);
  EXPECT_EQ(server->client().Get("/healthz")->status, 200);
}

// issue 24: a frame, once submitted, runs to its end past any deadline; with one renderer for
// every worker a 4096^2 frame made every render of the next 12 s a 504. Each worker renders on
// its own now: the long frame holds one, and the other answers.
class ServeTwoWorkersWithADeadline : public Serve {
 protected:
  std::vector<std::string> flags() const override {
    return {"--workers", "2", "--queue", "0", "--deadline-ms", std::to_string(static_cast<int>(budget(1.5) * 1000))};
  }
};

TEST_F(ServeTwoWorkersWithADeadline, AFrameThatRunsLongHoldsOnlyItsOwnWorker) {
  ASSERT_EQ(postGlb(kBunny, "?width=64&height=64")->status, 200);  // the first renderer made, its shaders compiled
  std::thread large([&] { postGlb(kBunny, "?width=4096&height=4096&format=exr"); });
  for (int i = 0; i < 1000 && metric(metrics(), "lucent_renders_in_flight") < 1; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // its frame submitted
  for (int i = 0; i < 3; ++i) {
    const auto asked = std::chrono::steady_clock::now();
    auto small = postGlb(kBunny, "?width=64&height=64");
    ASSERT_TRUE(small);
    EXPECT_EQ(small->status, 200) << "render " << i << " waited for the long frame's renderer: " << small->body;
    EXPECT_LT(secondsSince(asked), budget(1.5)) << i;
  }
  large.join();  // answered 504 at its deadline, perhaps, while its frame runs on to its end
  for (int i = 0; i < 3000 && metric(metrics(), "lucent_renders_in_flight") > 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
}

// ---- issue 9: the deadline stops the work, slow clients cannot starve the service, hostile
// models over HTTP leave it alive and free.

// A .gltf of one triangle (positions in a data: URI), with `edit` applied to its JSON.
std::string triangleGltf(const std::function<void(json&)>& edit = {}) {
  json g = {
      {"asset", {{"version", "2.0"}}},
      {"buffers", {{{"byteLength", 36}, {"uri", "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}}}},
      {"bufferViews", {{{"buffer", 0}, {"byteLength", 36}}}},
      {"accessors", {{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}}}},
      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}}}}}}},
      {"nodes", {{{"mesh", 0}}}},
      {"scenes", {{{"nodes", {0}}}}}};
  if (edit) edit(g);
  return g.dump();
}

httplib::Result postGltf(const ServerProcess& server, const std::string& gltf) {
  const httplib::MultipartFormDataItems items = {{"scene", sceneFor("m.gltf"), "", "application/json"},
                                                 {"m.gltf", gltf, "m.gltf", "model/gltf+json"}};
  return server.client().Post("/v1/render", items);
}

TEST_F(Serve, HostileModelsAreRefusedQuicklyAndTheServerStaysFree) {
  ASSERT_EQ(postGltf(*server, triangleGltf())->status, 200);
  const std::vector<std::pair<std::string, std::function<void(json&)>>> hostile = {
      {"/bufferViews/0", [](json& g) { g["bufferViews"][0]["byteOffset"] = ~uint64_t(0) - 15; }},
      {"/accessors/0", [](json& g) { g["accessors"][0]["byteOffset"] = ~uint64_t(0) - 27; }},
      {"node instances",
       [](json& g) {
         g["nodes"] = json::array();
         for (int i = 0; i < 41; ++i) g["nodes"].push_back(i < 40 ? json{{"children", {i + 1, i + 1}}} : json{{"mesh", 0}});
       }},
      {"more than",  // the triangle limit or the decoded-bytes budget, whichever is checked first
       [](json& g) {
         g["accessors"] = json::array();
         const char* names[] = {"POSITION", "NORMAL", "TANGENT", "TEXCOORD_0", "TEXCOORD_1", "COLOR_0", "_THICKNESS"};
         for (int i = 0; i < 7; ++i) {
           g["accessors"].push_back({{"componentType", 5126}, {"count", 100'000'000}, {"type", i ? "VEC4" : "VEC3"}});
           g["meshes"][0]["primitives"][0]["attributes"][names[i]] = i;
         }
       }},
      {"nested deeper", [](json& g) { g["extras"] = json::parse(std::string(200, '[') + std::string(200, ']')); }},
      // issue 24: an image's bufferView past its buffer was copied by the image callback (SIGSEGV
      // for every client), and a sparse count of 2^62 reached tinygltf's int as 0.
      {"/bufferViews/1",
       [](json& g) {
         g["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 4}, {"byteLength", 1 << 20}});
         g["images"] = {{{"bufferView", 1}, {"mimeType", "image/png"}}};
       }},
      {"/accessors/0/sparse/count",
       [](json& g) {
         g["accessors"][0]["sparse"] = {
             {"count", uint64_t(1) << 62}, {"indices", {{"bufferView", 0}, {"componentType", 5125}}}, {"values", {{"bufferView", 0}}}};
       }},
  };
  for (const auto& [needle, edit] : hostile) {
    const auto start = std::chrono::steady_clock::now();
    auto r = postGltf(*server, triangleGltf(edit));
    ASSERT_TRUE(r) << needle;
    EXPECT_GE(r->status, 400) << needle;
    EXPECT_LT(r->status, 500) << needle << ": " << r->body;
    EXPECT_NE(r->body.find(needle), std::string::npos) << r->body;
    EXPECT_LT(secondsSince(start), budget(1.0)) << needle;
    if (needle[0] == '/') {  // a problem inside the file: the file, and a JSON pointer that is one
      EXPECT_EQ(problemOf(r)["errors"][0]["file"], "m.gltf") << r->body;
      EXPECT_EQ(problemOf(r)["errors"][0]["pointer"].get<std::string>().rfind(needle, 0), 0u) << r->body;
    }
  }
  EXPECT_EQ(server->client().Get("/healthz")->status, 200);
  EXPECT_EQ(postGltf(*server, triangleGltf())->status, 200) << "a worker is still free";
}

// One worker, a deadline of 1.5 s, short header and body timeouts (each widened by the
// build's budget scale).
const double kShortSeconds = budget(1.5);

class ServeWithShortDeadline : public Serve {
 protected:
  std::vector<std::string> flags() const override {
    const std::string ms = std::to_string(static_cast<int>(kShortSeconds * 1000));
    return {"--workers", "1", "--queue", "0", "--deadline-ms", ms, "--header-timeout-ms", ms, "--body-timeout-ms", ms};
  }
  // The one worker takes the next request: a busy one, with no queue, answers 503 at once. The
  // process's first render may itself outlive the 1.5 s deadline on a loaded machine (shader
  // JIT): a 504 says the worker ran it too.
  void expectTheWorkerTakesARender() {
    const int status = postGlb(asset("Box/Box.glb"), "?width=16&height=16")->status;
    EXPECT_TRUE(status == 200 || status == 504) << status;
  }
  // A bake of about half a billion rays: far longer than the deadline.
  httplib::Result longBake() {
    return postGlb(asset("BoxTextured/BoxTextured.glb"), "?resolution=1024&samples=1024&mode=texture", "/v1/bake");
  }
};

TEST_F(ServeWithShortDeadline, TheDeadlineStopsTheBakeAndFreesTheWorker) {
  const auto start = std::chrono::steady_clock::now();
  auto r = longBake();
  EXPECT_EQ(r->status, 504) << r->body;
  EXPECT_LT(secondsSince(start), 2 * kShortSeconds);
  const auto answered = std::chrono::steady_clock::now();
  while (metric(metrics(), "lucent_renders_in_flight") > 0 && secondsSince(answered) < 5)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_LT(secondsSince(answered), budget(1.0)) << "the worker was freed within a second of the 504";
  EXPECT_EQ(server->client().Get("/readyz")->status, 200);
  expectTheWorkerTakesARender();
}

TEST_F(ServeWithShortDeadline, SigtermDuringALongBakeEndsWithinTheDeadline) {
  std::thread bake([&] { longBake(); });
  for (int i = 0; i < 1000 && metric(metrics(), "lucent_renders_in_flight") < 1; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(server->terminate(10 * kBudgetScale), 0) << server->log();
  EXPECT_LT(secondsSince(start), kShortSeconds + budget(2.0));
  bake.join();
}

// A raw loopback connection that sends its request one header line at a time.
class SlowClient {
 public:
  explicit SlowClient(int port) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(static_cast<uint16_t>(port));
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) == 0;
    send("POST /v1/render HTTP/1.1\r\nHost: 127.0.0.1\r\n");
  }
  ~SlowClient() { ::close(fd_); }
  bool connected() const { return connected_; }
  // False once the server has closed the connection.
  bool send(const std::string& text) { return ::send(fd_, text.data(), text.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(text.size()); }
  // What the server answers, until it closes the connection or 5 s pass.
  std::string answer() {
    std::string out;
    char buffer[4096];
    pollfd p{fd_, POLLIN, 0};
    while (::poll(&p, 1, 5000) > 0) {
      const ssize_t n = ::recv(fd_, buffer, sizeof(buffer), 0);
      if (n <= 0) break;
      out.append(buffer, static_cast<size_t>(n));
    }
    return out;
  }
  // Whether the server has closed the connection (whatever it answered before).
  bool closedByServer() {
    char buffer[4096];
    for (;;) {
      const ssize_t n = ::recv(fd_, buffer, sizeof(buffer), MSG_DONTWAIT);
      if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK)) return true;
      if (n < 0) return false;
    }
  }

 private:
  int fd_ = -1;
  bool connected_ = false;
};

// issue 24: bodies were read (and copied) before anything counted them, so 16 uploads of 63 MB
// at once took 2.9 GB. Here the budget is 1 MB: a body that would pass it waits its turn as a
// 503, refused before it is read.
class ServeWithASmallBodyBudget : public Serve {
 protected:
  std::vector<std::string> flags() const override { return {"--max-bodies-bytes", "1000000"}; }
};

TEST_F(ServeWithASmallBodyBudget, ABodyPastTheBudgetIsRefusedBeforeItIsRead) {
  auto slow = std::make_unique<SlowClient>(server->port());
  ASSERT_TRUE(slow->send("Content-Type: model/gltf-binary\r\nContent-Length: 900000\r\n\r\n"));  // and no body yet
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  auto busy = postGlb(kBunny, "", "/v1/models");  // 137 kB more than the budget leaves
  ASSERT_TRUE(busy);
  EXPECT_EQ(busy->status, 503);
  EXPECT_EQ(busy->get_header_value("Retry-After"), "1");
  EXPECT_NE(problemOf(busy)["detail"].get<std::string>().find("--max-bodies-bytes"), std::string::npos);
  EXPECT_EQ(server->client().Get("/healthz")->status, 200) << "a request without a body is not held";
  // cpp-httplib 0.11 reads a chunked body, or one with no length, without a bound (CVE-2025-46728):
  // only a Content-Length is read, and one past --max-body-bytes is refused before it is.
  SlowClient chunked(server->port());
  chunked.send("Content-Type: model/gltf-binary\r\nTransfer-Encoding: chunked\r\n\r\n");
  SlowClient unmeasured(server->port());
  unmeasured.send("Content-Type: model/gltf-binary\r\n\r\n");
  SlowClient huge(server->port());
  huge.send("Content-Type: model/gltf-binary\r\nContent-Length: 99999999999\r\n\r\n");
  EXPECT_NE(chunked.answer().find("HTTP/1.1 411"), std::string::npos);
  EXPECT_NE(unmeasured.answer().find("HTTP/1.1 411"), std::string::npos);
  EXPECT_NE(huge.answer().find("HTTP/1.1 413"), std::string::npos);
  slow.reset();  // the slow upload gives up: its share of the budget is free again
  int status = 0;
  for (int i = 0; i < 50 && status != 200; ++i, std::this_thread::sleep_for(std::chrono::milliseconds(100)))
    status = postGlb(kBunny, "", "/v1/models")->status;
  EXPECT_EQ(status, 200);
}

// issue 24: 140 connections that sent nothing made /healthz take 4.5 s (300: 9.5 s), each holding
// one of 128 HTTP threads through the keep-alive wait; idle, they hold none now.
TEST_F(Serve, ThreeHundredIdleConnectionsLeaveHealthUnder100Ms) {
  std::vector<int> idle;
  for (int i = 0; i < 300; ++i) {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(static_cast<uint16_t>(server->port()));
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ASSERT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)), 0);
    idle.push_back(fd);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // accepted, and waiting
  double slowest = 0;
  for (int i = 0; i < 5; ++i) {
    const auto asked = std::chrono::steady_clock::now();
    auto health = server->client().Get("/healthz");
    ASSERT_TRUE(health);
    EXPECT_EQ(health->status, 200);
    slowest = std::max(slowest, secondsSince(asked));
  }
  std::printf("/healthz under 300 idle connections: %.1f ms at most\n", slowest * 1000);
  EXPECT_LT(slowest, budget(0.1));
  for (int fd : idle) ::close(fd);
}

TEST_F(ServeWithShortDeadline, SixtyFourSlowHeaderClientsLeaveHealthAnsweringAndAreClosed) {
  std::vector<std::unique_ptr<SlowClient>> slow;
  for (int i = 0; i < 64; ++i) slow.push_back(std::make_unique<SlowClient>(server->port()));
  for (const auto& c : slow) ASSERT_TRUE(c->connected());
  const auto start = std::chrono::steady_clock::now();
  for (int round = 0; round < 4; ++round) {  // one header line each every 300 ms, as a slowloris would
    for (const auto& c : slow) c->send("X-Slow: " + std::to_string(round) + "\r\n");
    const auto asked = std::chrono::steady_clock::now();
    auto health = server->client().Get("/healthz");
    ASSERT_TRUE(health);
    EXPECT_EQ(health->status, 200);
    EXPECT_LT(secondsSince(asked), budget(1.0)) << "round " << round;
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
  }
  // The header timeout (1.5 s after each one's first byte) closes every one of them: the
  // first at once; the others as the server accepts them (the kernel's accept backlog of 5
  // holds some of 64 simultaneous connections back for a few seconds).
  while (!slow[0]->closedByServer() && secondsSince(start) < budget(10)) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_LT(secondsSince(start), kShortSeconds + budget(1.0));
  size_t closed = 0;
  while (closed < slow.size() && secondsSince(start) < budget(15)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    closed = 0;
    for (const auto& c : slow) closed += c->closedByServer();
  }
  EXPECT_EQ(closed, slow.size());
  expectTheWorkerTakesARender();
}

// POST /v1/models, then renders that name the model by id (interfaces.md): the same upload
// gets the same id, a render by id sends no model and reuses the parsed one, an unknown id
// is 404, and a model the loader refuses is refused at upload with its problem.
TEST_F(Serve, AnUploadedModelRendersByItsId) {
  auto c = server->client();
  auto up = postGlb(kBunny, "", "/v1/models");
  ASSERT_EQ(up->status, 200) << up->body;
  const json answer = json::parse(up->body);
  const std::string id = answer["id"];
  EXPECT_TRUE(std::regex_match(id, std::regex("[0-9a-f]{64}"))) << id;
  EXPECT_EQ(answer["triangles"], 5696);
  EXPECT_GT(answer["bounds"]["radius"].get<double>(), 0);
  EXPECT_EQ(json::parse(postGlb(kBunny, "", "/v1/models")->body)["id"], id) << "the id is the content's";

  const std::string byId = R"({"model": {"id": ")" + id + R"("}, "output": {"width": 64, "height": 64}})";
  auto first = c.Post("/v1/render", byId, "application/json");
  ASSERT_EQ(first->status, 200) << first->body;
  EXPECT_TRUE(isPng(first->body));
  EXPECT_NE(first->get_header_value("X-Lucent-Cache").find("model=hit"), std::string::npos) << "the upload parsed it";
  // The same image as the model uploaded with the scene.
  auto withFile =
      c.Post("/v1/render", multipart(R"({"model": {"uri": "model.glb"}, "output": {"width": 64, "height": 64}})", {{"model.glb", kBunny}}));
  ASSERT_EQ(withFile->status, 200) << withFile->body;
  EXPECT_EQ(withFile->body, first->body);

  auto unknown = c.Post("/v1/render", R"({"model": {"id": ")" + std::string(64, 'a') + R"("}})", "application/json");
  EXPECT_EQ(unknown->status, 404);
  EXPECT_NE(problemOf(unknown)["detail"].get<std::string>().find("POST /v1/models"), std::string::npos);

  auto bad = c.Post("/v1/models", "not a model", "model/gltf-binary");
  EXPECT_EQ(bad->status, 400);
  EXPECT_NE(problemOf(bad)["detail"].get<std::string>().find("model.glb"), std::string::npos);
  EXPECT_EQ(c.Post("/v1/models", "{}", "application/json")->status, 415);

  // A .gltf with its .bin and texture, the model in the part named "model".
  const std::string dir = asset("BoxTextured/glTF/");
  httplib::MultipartFormDataItems parts = {{"model", fileBytes(dir + "BoxTextured.gltf"), "BoxTextured.gltf", "model/gltf+json"},
                                           {"BoxTextured0.bin", fileBytes(dir + "BoxTextured0.bin"), "BoxTextured0.bin", ""},
                                           {"CesiumLogoFlat.png", fileBytes(dir + "CesiumLogoFlat.png"), "CesiumLogoFlat.png", ""}};
  auto gltf = c.Post("/v1/models", parts);
  ASSERT_EQ(gltf->status, 200) << gltf->body;
  auto box =
      c.Post("/v1/render", R"({"model": {"id": ")" + json::parse(gltf->body)["id"].get<std::string>() + R"("}})", "application/json");
  EXPECT_EQ(box->status, 200) << box->body;
  parts.pop_back();
  EXPECT_EQ(c.Post("/v1/models", parts)->status, 400) << "its texture is missing";
}

// An uploaded model's animations are in its upload's answer; each pose a render names is a
// model of its own in the model cache (the rest pose is the upload's), and a second render of
// a pose reuses it.
TEST_F(Serve, EachPoseOfAnUploadedModelIsCachedApart) {
  auto c = server->client();
  auto up = postGlb(asset("CesiumMan/CesiumMan.glb"), "", "/v1/models");
  ASSERT_EQ(up->status, 200) << up->body;
  const json answer = json::parse(up->body);
  ASSERT_EQ(answer["animations"].size(), 1u) << up->body;
  EXPECT_EQ(answer["animations"][0]["name"], "animation 0");
  EXPECT_NEAR(answer["animations"][0]["start"].get<double>(), 1 / 24.0, 1e-6);
  EXPECT_EQ(answer["animations"][0]["end"], 2.0);
  EXPECT_EQ(answer["variants"], json::array());
  auto render = [&](const std::string& animation) {
    return c.Post(
        "/v1/render",
        R"({"model": {"id": ")" + answer["id"].get<std::string>() + R"(")" + animation + R"(}, "output": {"width": 48, "height": 48}})",
        "application/json");
  };
  auto rest = render(""), walk = render(R"(, "animation": {"time": 1.2})"), again = render(R"(, "animation": {"clip": 0, "time": 1.2})");
  for (const auto* r : {&rest, &walk, &again}) ASSERT_EQ((*r)->status, 200) << (*r)->body;
  EXPECT_NE(rest->get_header_value("X-Lucent-Cache").find("model=hit"), std::string::npos) << rest->get_header_value("X-Lucent-Cache");
  EXPECT_NE(walk->get_header_value("X-Lucent-Cache").find("model=miss"), std::string::npos) << walk->get_header_value("X-Lucent-Cache");
  EXPECT_NE(again->get_header_value("X-Lucent-Cache").find("model=hit"), std::string::npos) << again->get_header_value("X-Lucent-Cache");
  EXPECT_NE(walk->body, rest->body);
  EXPECT_EQ(walk->body, again->body);
  auto unknown = render(R"(, "animation": {"clip": "run"})");
  EXPECT_EQ(unknown->status, 400) << unknown->body;
  EXPECT_NE(problemOf(unknown)["detail"].get<std::string>().find("no animation named 'run'"), std::string::npos) << unknown->body;
}

TEST_F(Serve, ThePreviewPageAndItsSamplesAreServed) {
  auto c = server->client();
  auto page = c.Get("/");
  ASSERT_EQ(page->status, 200);
  EXPECT_EQ(page->get_header_value("Content-Type"), "text/html; charset=utf-8");
  EXPECT_EQ(page->body, fileBytes(LUCENT_SOURCE_DIR "/server/service/preview/index.html"));
  auto bunny = c.Get("/samples/bunny.glb");
  ASSERT_EQ(bunny->status, 200);
  EXPECT_EQ(bunny->body, fileBytes(kBunny));
  EXPECT_EQ(c.Get("/samples/passwd")->status, 404);
  EXPECT_EQ(c.Get("/samples/../../etc/passwd")->status, 404);
}

// issue 24: a developer's local service is reachable from every page the developer opens.
TEST_F(Serve, WhatABrowserMustNotSendIsRefusedAndEveryResponseSaysNosniff) {
  auto c = server->client();
  const std::string self = "127.0.0.1:" + std::to_string(server->port());
  // DNS rebinding: a name the service was not told it answers to.
  auto rebound = c.Get("/healthz", {{"Host", "attacker.example:" + std::to_string(server->port())}});
  ASSERT_TRUE(rebound);
  EXPECT_EQ(rebound->status, 421);
  EXPECT_NE(problemOf(rebound)["detail"].get<std::string>().find("--allowed-host"), std::string::npos);
  EXPECT_EQ(c.Get("/healthz", {{"Host", "localhost:" + std::to_string(server->port())}})->status, 200);
  // A page elsewhere posting a model (a "simple" request: no preflight) is refused before its body is read.
  auto crossSite = c.Post("/v1/models", {{"Origin", "https://attacker.example"}}, fileBytes(kBunny), "model/gltf-binary");
  EXPECT_EQ(crossSite->status, 403);
  EXPECT_EQ(c.Post("/v1/models", {{"Sec-Fetch-Site", "cross-site"}}, fileBytes(kBunny), "model/gltf-binary")->status, 403);
  EXPECT_EQ(c.Post("/v1/models", {{"Origin", "null"}}, fileBytes(kBunny), "model/gltf-binary")->status, 403);
  // A body without a Content-Type was answered 413 "too large" from 10 kB up.
  auto untyped = c.Post("/v1/models", {}, fileBytes(kBunny), "");
  EXPECT_EQ(untyped->status, 415) << untyped->body;
  // The service's own page, and clients that are not browsers, are not affected.
  EXPECT_EQ(c.Post("/v1/models", {{"Origin", "http://" + self}}, fileBytes(kBunny), "model/gltf-binary")->status, 200);
  EXPECT_EQ(postGlb(kBunny, "", "/v1/models")->status, 200);
  for (const char* route : {"/", "/healthz", "/v1/schema", "/no-such-route"}) {
    auto r = c.Get(route);
    EXPECT_EQ(r->get_header_value("X-Content-Type-Options"), "nosniff") << route;
    EXPECT_EQ(r->get_header_value("Cache-Control"), "no-store") << route;
  }
  const std::string policy = c.Get("/")->get_header_value("Content-Security-Policy");
  EXPECT_NE(policy.find("frame-ancestors 'none'"), std::string::npos) << policy;
  EXPECT_NE(policy.find("script-src 'sha256-"), std::string::npos) << policy;
}

class ServeWithASmallModelStore : public Serve {
 protected:
  std::vector<std::string> flags() const override { return {"--model-store-bytes", "300000"}; }
};

// The store keeps what fits (300 kB here: the bunny is 137 kB, the spheres 291 kB): a second
// model evicts the first, whose id is then 404 until it is uploaded again.
TEST_F(ServeWithASmallModelStore, AnEvictedModelIsUnknownUntilUploadedAgain) {
  auto c = server->client();
  const std::string bunny = json::parse(postGlb(kBunny, "", "/v1/models")->body)["id"];
  const std::string render = R"({"model": {"id": ")" + bunny + R"("}, "output": {"width": 32, "height": 32}})";
  EXPECT_EQ(c.Post("/v1/render", render, "application/json")->status, 200);
  ASSERT_EQ(postGlb(asset("MetalRoughSpheresNoTextures/MetalRoughSpheresNoTextures.glb"), "", "/v1/models")->status, 200);
  EXPECT_EQ(c.Post("/v1/render", render, "application/json")->status, 404);
  EXPECT_EQ(json::parse(postGlb(kBunny, "", "/v1/models")->body)["id"], bunny);
  EXPECT_EQ(c.Post("/v1/render", render, "application/json")->status, 200);
  // A model the store cannot hold is refused, not answered with an id no render could use.
  auto tooLarge = postGlb(asset("LeePerrySmith/LeePerrySmith.glb"), "", "/v1/models");
  EXPECT_EQ(tooLarge->status, 413);
  EXPECT_NE(problemOf(tooLarge)["detail"].get<std::string>().find("--model-store-bytes"), std::string::npos);
}

// Two replicas, each with a disk cache of its own, share a bake cache in a real Redis: what
// one bakes the other reads instead of baking; with Redis gone mid-run both still answer, baking.
TEST(ServeReplicas, ShareTheirBakesThroughRedisAndBakeWithoutIt) {
  lucent::test::RedisServer redis;
  ASSERT_TRUE(redis.running());
  const lucent::test::ScratchDirectory scratch("lucent-replicas");
  ServerProcess a({"--bake-redis", redis.address()}, (scratch.path() / "a").string());
  ServerProcess b({"--bake-redis", redis.address()}, (scratch.path() / "b").string());
  ASSERT_GT(a.port(), 0);
  ASSERT_GT(b.port(), 0);
  auto render = [&](ServerProcess& server, int samples) {
    const std::string scene =
        sceneFor("bunny.glb", R"(, "materials": [{"match": "*", "translucency": {"thickness": {"bake": {"samples": )" +
                                  std::to_string(samples) + R"(, "resolution": 128}}}}])");
    return server.client().Post("/v1/render", multipart(scene, {{"bunny.glb", kBunny}}));
  };
  auto first = render(a, 16);
  ASSERT_EQ(first->status, 200) << first->body;
  EXPECT_NE(first->get_header_value("X-Lucent-Cache").find("bake=miss"), std::string::npos);
  auto second = render(b, 16);
  ASSERT_EQ(second->status, 200) << second->body;
  EXPECT_NE(second->get_header_value("X-Lucent-Cache").find("bake=hit"), std::string::npos) << "replica b read replica a's bake";
  EXPECT_EQ(second->body, first->body);
  redis.stop();
  auto without = render(b, 24);
  ASSERT_EQ(without->status, 200) << without->body;
  EXPECT_NE(without->get_header_value("X-Lucent-Cache").find("bake=miss"), std::string::npos);
  EXPECT_NE(b.log().find("the shared bake cache at " + redis.address()), std::string::npos) << b.log();
  EXPECT_EQ(a.terminate(), 0);
  EXPECT_EQ(b.terminate(), 0);
}

}  // namespace
