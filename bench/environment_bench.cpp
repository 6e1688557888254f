// What an environment costs to make ready (issue 12, image-based lighting): each CPU stage of
// renderer/environment timed on its own, N runs each, medians, side by side in one process:
// the built-in studio's map, its SH projection, the specular prefilter at a few sample counts,
// and the BRDF table with its error against 4096 samples. The studio's lighting and the table
// are computed at build time (builtin_tables.h); an environment file pays the SH and the
// prefilter (PrefilterSettings: 32 samples at level 1) on its first render in a renderer.
//   build/bench/environment_bench [runs]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "core/elapsed.h"
#include "environment/brdf_lut.h"
#include "environment/irradiance_sh.h"
#include "environment/specular_prefilter.h"
#include "environment/studio_environment.h"

namespace {

using Clock = std::chrono::steady_clock;

double medianMs(int runs, const std::function<void()>& work) {
  std::vector<double> times;
  for (int i = 0; i < runs; ++i) {
    const auto start = Clock::now();
    work();
    times.push_back(lucent::msSince(start));
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  using namespace lucent;
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const EquirectImage& studio = studioEnvironment();
  std::printf("%-44s %10s\n", "stage", "median ms");
  const auto row = [&](const std::string& what, const std::function<void()>& work) {
    std::printf("%-44s %10.2f\n", what.c_str(), medianMs(runs, work));
  };
  row("studio map 256x128, 4x4 directions a texel", [] {
    EquirectImage e = makeEquirect(256, 128);
    for (int y = 0; y < e.height; ++y)
      for (int x = 0; x < e.width; ++x) e.at(x, y) = glm::vec3(studioRadiance(texelDirection(e, x, y)));
  });
  row("SH projection of the studio", [&] { projectIrradiance(studio); });
  for (int samples : {16, 32, 48, 64})
    row("prefilter, 6 levels, " + std::to_string(samples) + " samples at level 1, doubling", [&] {
      PrefilterSettings s;
      s.samples = samples;
      prefilterSpecular(studio, s);
    });
  // The table's error: its largest difference from one made with 4096 samples a texel.
  const BrdfLut exact = computeBrdfLut(32, 4096);
  for (int samples : {64, 128, 256, 512}) {
    double error = 0;
    const BrdfLut t = computeBrdfLut(32, samples);
    for (size_t i = 0; i < t.texels.size(); ++i)
      for (int c = 0; c < 3; ++c) error = std::max(error, double(std::abs(t.texels[i][c] - exact.texels[i][c])));
    std::printf("%-44s %10.2f   max error %.1e\n", ("BRDF table 32x32, " + std::to_string(samples) + " samples").c_str(),
                medianMs(runs, [&] { computeBrdfLut(32, samples); }), error);
  }
  return 0;
}
