// Every input the fuzzers ever found a problem with, kept under tests/fuzz/regressions/<target>/,
// replayed through the same target functions: it must come back as a clean refusal. Files are
// listed when the test runs, never when it is discovered.
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>

#include <gtest/gtest.h>

#include "fuzz_targets.h"

namespace lucent::fuzz {
namespace {

namespace fs = std::filesystem;

void replay(const std::string& target, const std::function<void(const uint8_t*, size_t)>& run) {
  const fs::path dir = fs::path(LUCENT_FUZZ_REGRESSIONS) / target;
  ASSERT_TRUE(fs::is_directory(dir)) << dir << " is missing";
  size_t replayed = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!entry.is_regular_file() || entry.path().filename() == ".gitkeep") continue;
    std::ifstream in(entry.path(), std::ios::binary);
    const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    SCOPED_TRACE(entry.path().string());
    EXPECT_NO_THROW(run(bytes.data(), bytes.size()));
    ++replayed;
  }
  ::testing::Test::RecordProperty("replayed", static_cast<int>(replayed));
}

TEST(FuzzRegressions, GltfLoader) { replay("gltf", gltfLoader); }
TEST(FuzzRegressions, SceneParser) { replay("scene", sceneParser); }
TEST(FuzzRegressions, RequestParser) { replay("request", requestParser); }
TEST(FuzzRegressions, EnvironmentDecoder) { replay("environment", environmentDecoder); }
TEST(FuzzRegressions, BakeEntryParser) { replay("bake-entry", bakeEntryParser); }
TEST(FuzzRegressions, ManifestParser) { replay("manifest", manifestParser); }
TEST(FuzzRegressions, TextureDecoder) { replay("texture", textureDecoder); }

}  // namespace
}  // namespace lucent::fuzz
