// Run time against error for the final image (issue 13), one knob at a time: each point is the
// image a user would get (512x512, 8-bit PNG's display colour before rounding), timed warm in
// this process, and compared with lucent's own image at that knob's highest setting, every
// other setting equal:
//   antialias   none, fxaa, ssaa4 against 16 samples a pixel (the scene at 4x the size,
//               antialias none, averaged 4x4);
//   precision   the Display G-buffer against the Float one (a 16-bit PNG), antialias none (FXAA's
//               edge test flips on the smallest change of colour);
//   samples     bake rays a point, 8 .. 512, against 1024 rays (the bake's time);
//   resolution  the thickness map's, 128 .. 1024 at 64 rays, against 1024^2 at 1024 rays;
//   mode        vertex against texture (bakes of 64 rays);
//   lights      1 .. 64 lights: the time only, as no light is approximated.
// Thickness points use antialias none, so that only the thickness differs.
// Error on the pixels either image covers, of the display colour over black and the alpha:
// RMSE, PSNR, and the 99.9th percentile of the relative error (to the reference, floored at
// one 8-bit step).
//   build/bench/image_error_bench [runs] [csv-path] [knobs]
// (defaults: 5 runs, image_error_bench.csv, every knob; knobs: a comma-separated list)
// Bakes are cached under $TMPDIR/lucent-bench/image-error-cache, so that a rerun bakes only what
// it times: the references stay.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "core/file_resolver.h"
#include "gltf/gltf_loader.h"
#include "gpu/process_settings.h"
#include "gpu/renderer.h"
#include "image/srgb.h"
#include "pipeline/scene_render.h"

namespace {

using namespace lucent;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Subject {
  std::string name, path;
  std::string lights;  // JSON
  std::shared_ptr<const Model> model;
};

// A scene with `material` (the JSON members of a material override) and `output` (the members
// of output beyond its size).
std::string sceneJson(const std::string& material, int size, const std::string& output, const std::string& lights) {
  return R"({"model": {"uri": "m"}, "lights": )" + lights + R"(, "materials": [{"match": "*", )" + material +
         R"(}], "output": {"width": )" + std::to_string(size) + R"(, "height": )" + std::to_string(size) + ", " + output + "}}";
}

struct Image {
  int size = 0;
  std::vector<float> rgba;
};

// The box filter of `factor` x `factor` pixels: a supersampled image to the output's size. As
// lucent's SSAA resolve does, it averages the display-referred colour premultiplied by alpha
// before the sRGB transfer function, and stores straight alpha.
Image downsample(const Image& big, int factor) {
  const int size = big.size / factor;
  std::vector<float> premultiplied(size_t(size) * size * 4, 0.0f);
  for (int y = 0; y < big.size; ++y)
    for (int x = 0; x < big.size; ++x) {
      const float* in = &big.rgba[(size_t(y) * big.size + x) * 4];
      float* out = &premultiplied[(size_t(y / factor) * size + x / factor) * 4];
      for (int c = 0; c < 3; ++c) out[c] += srgbDecode(in[c]) * in[3];
      out[3] += in[3];
    }
  Image image{size, std::vector<float>(premultiplied.size())};
  for (size_t p = 0; p < premultiplied.size() / 4; ++p) {
    const float a = premultiplied[p * 4 + 3] / float(factor * factor);
    for (int c = 0; c < 3; ++c) image.rgba[p * 4 + c] = a > 0 ? srgbEncode(premultiplied[p * 4 + c] / float(factor * factor) / a) : 0.0f;
    image.rgba[p * 4 + 3] = a;
  }
  return image;
}

struct Error {
  double rmse = 0, psnr = 0, p999 = 0;
};

// Compared as the images look over black (colour x alpha), and their alpha.
Error errorOf(const Image& got, const Image& reference) {
  std::vector<double> relative;
  double squares = 0;
  for (size_t p = 0; p < got.rgba.size() / 4; ++p) {
    const float *g = &got.rgba[p * 4], *r = &reference.rgba[p * 4];
    if (g[3] == 0 && r[3] == 0) continue;
    for (int c = 0; c < 4; ++c) {
      const double expected = c < 3 ? r[c] * r[3] : r[3], d = (c < 3 ? g[c] * g[3] : g[3]) - expected;
      squares += d * d;
      relative.push_back(std::abs(d) / std::max(expected, 1.0 / 255));
    }
  }
  Error e;
  if (relative.empty()) return e;
  e.rmse = std::sqrt(squares / relative.size());
  e.psnr = e.rmse > 0 ? 20 * std::log10(1 / e.rmse) : INFINITY;
  std::sort(relative.begin(), relative.end());
  e.p999 = relative[std::min(relative.size() - 1, size_t(relative.size() * 0.999))];
  return e;
}

struct Point {
  std::string knob, subject, setting;
  double ms;  // what the setting costs: the frame's, or the bake's for thickness knobs
  Error error;
  bool timedOnly = false;  // lights: nothing to compare
};

class Bench {
 public:
  Bench(int runs, const std::filesystem::path& cacheDir)
      : runs_(runs), bakes_(std::make_shared<bake::BakeCache>(cacheDir.string(), 8ull << 30)) {}

  // The image of `json`, and its warm frame's median time over `runs_` (after one untimed frame).
  // Its bakes go through the disk cache: the references are baked once, not at every run.
  Image frame(const Subject& s, const std::string& json, double* frameMs = nullptr) {
    const SceneDescription scene = parseScene(json);
    const DirectoryResolver files(std::filesystem::path(s.path).parent_path().string());
    RenderedScene r = renderScene(scene, s.model, bakes_, renderer_, files);
    if (frameMs) {
      std::vector<double> times;
      for (int i = 0; i < runs_; ++i) times.push_back(renderScene(scene, s.model, bakes_, renderer_, files).frame.stats.totalMs);
      *frameMs = median(times);
    }
    return {r.frame.width, std::move(r.frame.rgba)};
  }

  // The image of `json` and the time of its bake, baked afresh (no cache).
  Image baked(const Subject& s, const std::string& json, double& bakeMs) {
    const SceneDescription scene = parseScene(json);
    const DirectoryResolver files(std::filesystem::path(s.path).parent_path().string());
    ThicknessBakes uncached(nullptr);
    RenderedScene r = renderScene(scene, s.model, uncached, renderer_, files);
    bakeMs = r.baked.ms;
    return {r.frame.width, std::move(r.frame.rgba)};
  }

  std::vector<Point> points;

  void antialias(const Subject& s, const std::string& material) {
    const Image reference = downsample(frame(s, sceneJson(material, 2048, R"("antialias": "none", "bitDepth": 16)", s.lights)), 4);
    for (const char* aa : {"none", "fxaa", "ssaa4"}) {
      double ms = 0;
      const Image img = frame(s, sceneJson(material, 512, std::string(R"("antialias": ")") + aa + "\"", s.lights), &ms);
      points.push_back({"antialias", s.name, aa, ms, errorOf(img, reference)});
    }
    points.push_back({"antialias", s.name, "16 samples (reference)", 0, {}, true});
  }

  void precision(const Subject& s, const std::string& material) {
    double floatMs = 0, displayMs = 0;
    const Image reference = frame(s, sceneJson(material, 512, R"("antialias": "none", "bitDepth": 16)", s.lights), &floatMs);
    const Image img = frame(s, sceneJson(material, 512, R"("antialias": "none", "bitDepth": 8)", s.lights), &displayMs);
    points.push_back({"precision", s.name, "display (8-bit file)", displayMs, errorOf(img, reference)});
    points.push_back({"precision", s.name, "float (16-bit file, reference)", floatMs, {}, true});
  }

  // `bake`: the bake object's members beside those swept.
  void samples(const Subject& s, const std::string& translucency, const std::string& bake) {
    const Image reference = frame(s, thicknessScene(s, translucency, bake + R"(, "samples": 1024)"));
    for (int k : {8, 16, 32, 64, 128, 256, 512}) {
      double ms = 0;
      const Image img = baked(s, thicknessScene(s, translucency, bake + R"(, "samples": )" + std::to_string(k)), ms);
      points.push_back({"samples", s.name, std::to_string(k) + " rays", ms, errorOf(img, reference)});
    }
  }

  void resolution(const Subject& s, const std::string& translucency) {
    const Image reference = frame(s, thicknessScene(s, translucency, R"("mode": "texture", "resolution": 1024, "samples": 1024)"));
    for (int r : {128, 256, 512, 1024}) {
      double ms = 0;
      const Image img = baked(s, thicknessScene(s, translucency, R"("mode": "texture", "resolution": )" + std::to_string(r)), ms);
      points.push_back({"resolution", s.name, std::to_string(r) + "^2 at 64 rays", ms, errorOf(img, reference)});
    }
    double ms = 0;
    const Image vertex = baked(s, thicknessScene(s, translucency, R"("mode": "vertex")"), ms);
    points.push_back({"mode", s.name, "vertex at 64 rays", ms, errorOf(vertex, reference)});
    const Image texture = baked(s, thicknessScene(s, translucency, R"("mode": "texture")"), ms);
    points.push_back({"mode", s.name, "texture 512^2 at 64 rays", ms, errorOf(texture, reference)});
  }

  void lights(const Subject& s, const std::string& material) {
    for (int n : {1, 4, 16, 64}) {
      std::string rig = "[";
      for (int i = 0; i < n; ++i) {
        const double a = 2 * std::numbers::pi * i / n;
        rig += std::string(i ? ", " : "") + R"({"type": "point", "intensity": )" + std::to_string(8.0 / n) + R"(, "position": [)" +
               std::to_string(2 * std::cos(a)) + ", 1, " + std::to_string(2 * std::sin(a)) + "]}";
      }
      double ms = 0;
      frame(s, sceneJson(material, 512, R"("antialias": "fxaa")", rig + "]"), &ms);
      points.push_back({"lights", s.name, std::to_string(n) + " point lights", ms, {}, true});
    }
  }

  const Renderer& renderer() const { return renderer_; }

 private:
  std::string thicknessScene(const Subject& s, const std::string& translucency, const std::string& bake) const {
    return sceneJson(R"("translucency": {)" + translucency + R"(, "thickness": {"bake": {)" + bake + "}}}", 512, R"("antialias": "none")",
                     s.lights);
  }

  int runs_;
  Renderer renderer_{RendererOptions{}};
  ThicknessBakes bakes_;
};

void print(const std::vector<Point>& points, const std::string& csvPath) {
  std::ofstream csv(csvPath);
  csv << "knob,subject,setting,ms,rmse,psnr,p999\n";
  std::printf("%-10s %-20s %-30s %10s %10s %8s %10s\n", "knob", "subject", "setting", "ms", "RMSE", "PSNR", "p99.9 rel");
  for (const Point& p : points) {
    csv << p.knob << ',' << p.subject << ',' << p.setting << ',' << p.ms << ',' << p.error.rmse << ',' << p.error.psnr << ','
        << p.error.p999 << '\n';
    if (p.timedOnly)
      std::printf("%-10s %-20s %-30s %10.1f %10s %8s %10s\n", p.knob.c_str(), p.subject.c_str(), p.setting.c_str(), p.ms, "-", "-", "-");
    else
      std::printf("%-10s %-20s %-30s %10.1f %10.5f %8.1f %10.4f\n", p.knob.c_str(), p.subject.c_str(), p.setting.c_str(), p.ms,
                  p.error.rmse, p.error.psnr, p.error.p999);
  }
}

Subject subject(const std::string& name, const std::string& relativePath, const std::string& lights) {
  Subject s{name, std::string(LUCENT_ASSETS_DIR) + relativePath, lights, nullptr};
  Warnings warnings;
  DirectoryResolver files(std::filesystem::path(s.path).parent_path().string());
  s.model = loadModel(readFile(s.path), s.path, files, warnings);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(3, std::atoi(argv[1])) : 5;
  const std::string csvPath = argc > 2 ? argv[2] : "image_error_bench.csv";
  const auto dir = std::filesystem::temp_directory_path() / "lucent-bench";
  std::filesystem::create_directories(dir / "image-error-cache");
  keepFreedFrameMemory();
  useMesaShaderCache((dir / "mesa").string());

  // A back light (through the model, towards the eye) and a key light from the front.
  const std::string backAndKey = R"([{"type": "directional", "direction": [0.1, -0.2, 1], "intensity": 3},
                                     {"type": "directional", "direction": [-0.4, -0.6, -0.7], "intensity": 1.5}])";
  const Subject bunny = subject("bunny-144k", "/StanfordBunny-144k/bunny-144k.glb", backAndKey);
  const Subject head = subject("LeePerrySmith", "/LeePerrySmith/LeePerrySmith.glb", backAndKey);
  const Subject truck = subject("CesiumMilkTruck", "/CesiumMilkTruck/CesiumMilkTruck.glb", backAndKey);
  const std::string translucency = R"("power": 4, "distortion": 0.2, "scale": 1.5)";
  const std::string constant = R"("translucency": {)" + translucency + R"(, "thickness": {"value": 0.6}})";

  const std::string knobs = argc > 3 ? "," + std::string(argv[3]) + "," : "";
  auto wanted = [&](const char* knob) { return knobs.empty() || knobs.find("," + std::string(knob) + ",") != std::string::npos; };

  Bench bench(runs, dir / "image-error-cache");
  if (wanted("antialias")) {
    bench.antialias(bunny, constant);
    bench.antialias(truck, R"("roughnessFactor": 0.5)");
  }
  if (wanted("precision")) {
    bench.precision(bunny, constant);
    bench.precision(truck, R"("roughnessFactor": 0.5)");
  }
  if (wanted("samples")) {
    bench.samples(bunny, translucency, R"("mode": "vertex")");
    bench.samples(head, translucency, R"("mode": "texture")");
  }
  if (wanted("resolution")) bench.resolution(head, translucency);
  if (wanted("lights")) bench.lights(bunny, constant);

  std::printf("lucent image error against run time: 512x512, %d warm runs a point (medians); device: %s\n\n", runs,
              bench.renderer().deviceName().c_str());
  print(bench.points, csvPath);
  std::printf("\n%s written\n", csvPath.c_str());
  return 0;
}
