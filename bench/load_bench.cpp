// Loading a model, at rest and posed (issue 26, animation time): the loader's median time over
// N loads of each, side by side in one process, so that the pose's cost (animation_pose,
// skinning, morph_targets) is read against the rest pose's on the same model, and a model
// without animation against itself; and models whose geometry many nodes share (issue 27).
//   build/bench/load_bench [runs]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "core/elapsed.h"
#include "core/file_resolver.h"
#include "gltf/gltf_loader.h"

namespace {

using Clock = std::chrono::steady_clock;

struct Subject {
  const char* label;
  const char* path;  // under tests/assets
  std::optional<lucent::AnimationTime> pose;
};

double medianLoadMs(const Subject& s, int runs) {
  const std::string path = std::string(LUCENT_ASSETS_DIR) + "/" + s.path;
  const std::vector<uint8_t> bytes = lucent::readFile(path);
  lucent::DirectoryResolver files("");
  std::vector<double> times;
  for (int i = 0; i < runs; ++i) {
    lucent::Warnings warnings;
    const auto start = Clock::now();
    lucent::loadModel(bytes, path, files, warnings, {}, lucent::Cancellation::none(), s.pose);
    times.push_back(lucent::msSince(start));
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 15;
  const Subject subjects[] = {
      {"bunny-144k, rest (no animation)", "StanfordBunny-144k/bunny-144k.glb", std::nullopt},
      {"CesiumMan, rest (skinned)", "CesiumMan/CesiumMan.glb", std::nullopt},
      {"CesiumMan at 1.2 s", "CesiumMan/CesiumMan.glb", lucent::AnimationTime{0, 1.2}},
      {"AnimatedMorphCube, rest", "AnimatedMorphCube/AnimatedMorphCube.glb", std::nullopt},
      {"AnimatedMorphCube at 2.1 s", "AnimatedMorphCube/AnimatedMorphCube.glb", lucent::AnimationTime{0, 2.1}},
      {"MetalRoughSpheres (98 meshes, 1 sphere)", "MetalRoughSpheresNoTextures/MetalRoughSpheresNoTextures.glb", std::nullopt},
      {"SimpleInstancing (125 instances)", "SimpleInstancing/SimpleInstancing.glb", std::nullopt},
  };
  std::printf("%-42s %12s   (median of %d loads)\n", "model", "load ms", runs);
  for (const Subject& s : subjects) std::printf("%-42s %12.3f\n", s.label, medianLoadMs(s, runs));
  return 0;
}
