// One source for the bake's ranges: the baker's (bake_settings.h), which the command line and
// the service check their options against, are the scene schema's.
#include <gtest/gtest.h>

#include "bake_settings.h"
#include "core/error.h"
#include "pipeline/thickness_bakes.h"
#include "scene/scene_description.h"

namespace lucent {
namespace {

TEST(BakeRanges, AreTheSchemas) {
  const nlohmann::json schema = nlohmann::json::parse(sceneSchemaText());
  const nlohmann::json& bake = schema["definitions"]["bake"]["properties"];
  const std::pair<const char*, bake::SettingRange> ranges[] = {
      {"resolution", bake::kResolutionRange}, {"samples", bake::kSamplesRange}, {"dilate", bake::kDilateRange}};
  for (const auto& [name, range] : ranges) {
    EXPECT_EQ(bake[name]["minimum"], range.min) << name;
    EXPECT_EQ(bake[name]["maximum"], range.max) << name;
  }
  EXPECT_EQ(bake["maxDistance"]["maximum"].get<double>(), bake::kMaxDistanceLimit);
  EXPECT_EQ(bake["maxDistance"]["exclusiveMinimum"], 0);
}

// A query's or a flag's longest ray is held to the scene's limits: before, 1e20 passed there and
// was refused in a scene.
TEST(BakeRanges, TheLongestRayOfAQueryIsTheScenes) {
  BakeSettings s;
  setBakeOption(s, "max-distance", "1e15", "?max-distance");
  EXPECT_EQ(s.maxDistance, 1e15);
  EXPECT_THROW(setBakeOption(s, "max-distance", "1e20", "?max-distance"), InputError);
  EXPECT_THROW(setBakeOption(s, "max-distance", "0", "?max-distance"), InputError);
  setBakeOption(s, "max-distance", "1e-40", "?max-distance");  // above 0, as the schema's exclusiveMinimum
  EXPECT_EQ(s.maxDistance, 1e-40);
}

}  // namespace
}  // namespace lucent
