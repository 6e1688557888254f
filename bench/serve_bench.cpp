// Drives `lucent serve` on loopback with its own HTTP clients (cpp-httplib) and prints
// requests per second and p50/p99 latency for: thumbnails of distinct models; a material
// preview (one model, a new translucency power each request) with the model cache on and
// off, side by side; the preview page's sliders, each moved alone over an uploaded model
// (the server's render time, and whether it re-shaded); and a burst that overflows the queue.
//   build/bench/serve_bench [rounds]
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <mutex>
#include <numbers>
#include <string>
#include <thread>
#include <vector>

#include <httplib.h>

#include "core/elapsed.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string bytesOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// A server process on a free port, killed when done.
struct Server {
  pid_t pid = -1;
  int port = 0;
  std::string out;
  explicit Server(std::vector<std::string> flags) {
    out = (fs::temp_directory_path() / ("lucent-bench-" + std::to_string(::getpid()) + "-" + std::to_string(counter++))).string();
    const std::string cache = out + "-cache";
    std::vector<std::string> args = {LUCENT_BINARY, "serve", "--port", "0", "--cache-dir", cache};
    args.insert(args.end(), flags.begin(), flags.end());
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
    posix_spawn(&pid, LUCENT_BINARY, &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    for (int i = 0; i < 1000 && port == 0; ++i) {
      std::ifstream in(out);
      std::string line;
      if (std::getline(in, line) && line.find("listening") != std::string::npos)
        port = std::stoi(line.substr(line.rfind(':') + 1));
      else
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  ~Server() {
    ::kill(pid, SIGTERM);
    waitpid(pid, nullptr, 0);
    fs::remove(out);
    fs::remove_all(out + "-cache");
  }
  static inline int counter = 0;
};

struct Sample {
  int status;
  double ms;
};

struct Row {
  std::string scenario;
  std::vector<Sample> samples;
  double seconds = 0;
};

void print(const Row& r) {
  std::vector<double> ok, all;
  int busy = 0, failed = 0;
  for (const Sample& s : r.samples) {
    all.push_back(s.ms);
    if (s.status == 200)
      ok.push_back(s.ms);
    else if (s.status == 503)
      ++busy;
    else
      ++failed;
  }
  auto pct = [](std::vector<double> v, double p) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, static_cast<size_t>(p * v.size()))];
  };
  std::printf("%-40s %6zu %6zu %6d %6d %8.1f %8.1f %8.1f\n", r.scenario.c_str(), r.samples.size(), ok.size(), busy, failed,
              r.samples.size() / r.seconds, pct(all, 0.5), pct(all, 0.99));
}

// `clients` threads, each sending `each` requests made by `request(client, k)`.
Row drive(const std::string& name, int port, int clients, int each, const std::function<httplib::Result(httplib::Client&, int)>& request) {
  Row row{name, {}, 0};
  std::mutex m;
  const auto start = Clock::now();
  std::vector<std::thread> threads;
  for (int c = 0; c < clients; ++c) {
    threads.emplace_back([&, c] {
      httplib::Client client("127.0.0.1", port);
      client.set_read_timeout(300, 0);
      for (int k = 0; k < each; ++k) {
        const auto t0 = Clock::now();
        auto res = request(client, c * each + k);
        const double ms = lucent::msSince(t0);
        std::lock_guard lock(m);
        row.samples.push_back({res ? res->status : -1, ms});
      }
    });
  }
  for (auto& t : threads) t.join();
  row.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return row;
}

httplib::Result preview(httplib::Client& c, const std::string& model, int k) {
  const std::string scene = R"({"model": {"uri": "bunny.glb"}, "output": {"width": 256, "height": 256},
    "materials": [{"match": "*", "translucency": {"power": )" +
                            std::to_string(1 + k % 8) + R"(, "thickness": {"bake": {}}}}]})";
  return c.Post("/v1/render",
                httplib::MultipartFormDataItems{{"scene", scene, "", "application/json"}, {"bunny.glb", model, "bunny.glb", ""}});
}

// The preview page's scene (server/service/preview/index.html) over an uploaded model: a key light and a
// back light, a translucent material whose thickness is baked, at `size` (512: FXAA, as the page
// asks once a slider settles; 256: none, while it moves).
struct PageScene {
  int size = 512;
  double power = 4, keyIntensity = 2.5, rigTurn = 0, base = 0.8, azimuth = 30;
  std::string json(const std::string& id) const {
    auto travel = [](double azimuthDeg, double elevationDeg) {
      const double a = azimuthDeg * std::numbers::pi / 180, e = elevationDeg * std::numbers::pi / 180;
      return "[" + std::to_string(-std::sin(a) * std::cos(e)) + ", " + std::to_string(-std::sin(e)) + ", " +
             std::to_string(-std::cos(a) * std::cos(e)) + "]";
    };
    const std::string b = std::to_string(base);
    return R"({"model": {"id": ")" + id + R"("}, "camera": {"frame": {"azimuth": )" + std::to_string(azimuth) +
           R"(, "elevation": 15}}, "lights": [{"type": "directional", "direction": )" + travel(azimuth + rigTurn + 40, 35) +
           R"(, "intensity": )" + std::to_string(keyIntensity) + R"(}, {"type": "directional", "direction": )" +
           travel(azimuth + rigTurn + 180, 10) + R"(, "intensity": 3, "color": [1, 0.5, 0.3]}],
      "materials": [{"match": "*", "baseColorFactor": [)" +
           b + ", " + b + ", " + b + R"(, 1], "metallicFactor": 0, "roughnessFactor": 0.5,
        "translucency": {"power": )" +
           std::to_string(power) + R"(, "distortion": 0.2, "scale": 1, "tint": [1, 0.3, 0.2],
                         "thickness": {"bake": {"samples": 64}}}}],
      "output": {"width": )" +
           std::to_string(size) + R"(, "height": )" + std::to_string(size) + R"(, "antialias": ")" + (size == 512 ? "fxaa" : "none") +
           R"("}})";
  }
};

// The value of `name;dur=` in a Server-Timing header.
double timingOf(const std::string& header, const std::string& name) {
  const size_t at = header.find(name + ";dur=");
  return at == std::string::npos ? -1 : std::stod(header.substr(at + name.size() + 5));
}

// Each slider of the page moved alone, `steps` times, one request a step, over the uploaded
// bunny: the server's render time (Server-Timing `render`), the round trip, and how many frames
// took the G-buffer and the shadow maps of the frame before (X-Lucent-Cache).
void previewSliders(int steps) {
  Server s({"--workers", "1"});
  httplib::Client c("127.0.0.1", s.port);
  c.set_read_timeout(300, 0);
  const auto upload = c.Post(
      "/v1/models",
      httplib::MultipartFormDataItems{{"model", bytesOf(std::string(LUCENT_ASSETS_DIR) + "/StanfordBunny-5k/bunny.glb"), "bunny.glb", ""}});
  const std::string body = upload ? upload->body : "";
  const size_t at = body.find("\"id\":\""), end = at == std::string::npos ? at : body.find('"', at + 6);
  if (end == std::string::npos) {
    std::printf("upload failed\n");
    return;
  }
  const std::string id = body.substr(at + 6, end - at - 6);
  struct Slider {
    const char* name;
    void (*move)(PageScene&, int);
  };
  const Slider sliders[] = {
      {"translucency power, 512^2", [](PageScene& p, int k) { p.power = 2 + k % 9; }},
      {"key light intensity, 512^2", [](PageScene& p, int k) { p.keyIntensity = 1 + 0.25 * (k % 9); }},
      {"rig turn (light directions), 512^2", [](PageScene& p, int k) { p.rigTurn = 5.0 * (k % 9); }},
      {"base colour, 512^2", [](PageScene& p, int k) { p.base = 0.5 + 0.05 * (k % 9); }},
      {"camera azimuth, 512^2", [](PageScene& p, int k) { p.azimuth = 30 + 2 * (k % 9); }},
      {"translucency power, 256^2", [](PageScene& p, int k) { p.size = 256, p.power = 2 + k % 9; }},
      {"camera azimuth, 256^2", [](PageScene& p, int k) { p.size = 256, p.azimuth = 30 + 2 * (k % 9); }},
  };
  for (int warm = 0; warm < 2; ++warm)  // the bake, the pipelines of both sizes
    for (int size : {512, 256}) c.Post("/v1/render", PageScene{size}.json(id), "application/json");
  std::printf("\n%-40s %10s %10s %10s %10s\n", "preview slider (bunny 5k)", "render p50", "trip p50", "g-buffer", "shadows");
  for (const Slider& slider : sliders) {
    std::vector<double> render, trip;
    int gbufferHits = 0, shadowHits = 0;
    for (int k = 1; k <= steps; ++k) {
      PageScene p;
      slider.move(p, k);
      const auto t0 = Clock::now();
      const auto res = c.Post("/v1/render", p.json(id), "application/json");
      trip.push_back(lucent::msSince(t0));
      if (!res || res->status != 200) continue;
      render.push_back(timingOf(res->get_header_value("Server-Timing"), "render"));
      const std::string cache = res->get_header_value("X-Lucent-Cache");
      gbufferHits += cache.find("gbuffer=hit") != std::string::npos;
      shadowHits += cache.find("shadows=hit") != std::string::npos;
    }
    auto p50 = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      return v.empty() ? 0.0 : v[v.size() / 2];
    };
    std::printf("%-40s %10.1f %10.1f %6d/%-3d %6d/%-3d\n", slider.name, p50(render), p50(trip), gbufferHits, steps, shadowHits, steps);
  }
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  const int rounds = argc > 1 ? std::atoi(argv[1]) : 2;
  std::vector<std::string> models;
  for (const auto& e : fs::recursive_directory_iterator(LUCENT_ASSETS_DIR)) {
    const std::string p = e.path().string();
    if (e.path().extension() == ".glb" && p.find("meshopt") == std::string::npos) models.push_back(bytesOf(p));
  }
  const std::string bunny = bytesOf(std::string(LUCENT_ASSETS_DIR) + "/StanfordBunny-5k/bunny.glb");
  std::printf("%-40s %6s %6s %6s %6s %8s %8s %8s\n", "scenario", "sent", "200", "503", "other", "req/s", "p50 ms", "p99 ms");
  {
    Server s({"--workers", "2", "--queue", "16", "--model-cache-bytes", "0"});
    // Warm Mesa's shader cache and the device, then every model once a round, 2 clients.
    preview(*std::make_unique<httplib::Client>("127.0.0.1", s.port), bunny, 0);
    const int n = static_cast<int>(models.size());
    print(drive("thumbnails, " + std::to_string(n) + " distinct models, 256^2", s.port, 2, n * rounds / 2,
                [&](httplib::Client& c, int k) { return c.Post("/v1/render?width=256&height=256", models[k % n], "model/gltf-binary"); }));
  }
  // The material preview, with the model cache on and off, in the same run.
  double rps[2] = {0, 0};
  for (int cached = 1; cached >= 0; --cached) {
    Server s({"--workers", "2", "--queue", "16", "--model-cache-bytes", cached ? "1073741824" : "0"});
    httplib::Client warm("127.0.0.1", s.port);
    preview(warm, bunny, 0);  // bakes once (the bake cache is on in both)
    Row r = drive(std::string("material preview, model cache ") + (cached ? "on" : "off"), s.port, 1, 20 * rounds,
                  [&](httplib::Client& c, int k) { return preview(c, bunny, k + 1); });
    rps[cached] = r.samples.size() / r.seconds;
    print(r);
  }
  std::printf("%-40s %.2fx\n", "model cache on / off (req/s)", rps[1] / rps[0]);
  previewSliders(10 * rounds);
  {
    Server s({"--workers", "2", "--queue", "2"});
    httplib::Client warm("127.0.0.1", s.port);
    warm.Post("/v1/render?width=256&height=256", bunny, "model/gltf-binary");
    print(drive("burst: 32 clients at once, 2 workers, queue 2", s.port, 32, 1,
                [&](httplib::Client& c, int) { return c.Post("/v1/render?width=512&height=512", bunny, "model/gltf-binary"); }));
  }
  return 0;
}
