// One source for the bake's ranges: the baker's (bake_settings.h), which the command line and
// the service check their options against, are the scene schema's.
#include <gtest/gtest.h>

#include "bake_settings.h"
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
}

}  // namespace
}  // namespace lucent
