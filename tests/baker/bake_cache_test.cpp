#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bake_cache.h"
#include "core/content_hash.h"
#include "scratch_directory.h"

namespace lucent::bake {
namespace {
namespace fs = std::filesystem;

class BakeCacheTest : public ::testing::Test {
 protected:
  static BakeResult sampleResult(int resolution) {
    BakeResult r;
    r.mode = Mode::Texture;
    r.resolution = resolution;
    r.reason = "because";
    for (int i = 0; i < resolution * resolution; ++i) r.map.push_back(float(i) / (resolution * resolution));
    return r;
  }
  const test::ScratchDirectory scratch{"lucent-bake-cache"};
  const fs::path& dir = scratch.path();
};

TEST_F(BakeCacheTest, StoresAndLoadsExactly) {
  BakeCache cache(dir.string());
  const BakeResult r = sampleResult(16);
  EXPECT_FALSE(cache.load("k"));
  cache.store("k", r);
  const auto back = cache.load("k");
  ASSERT_TRUE(back);
  EXPECT_EQ(back->map, r.map);
  EXPECT_EQ(back->reason, r.reason);
  EXPECT_EQ(back->resolution, 16);
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().extension(), ".bake") << "no temporary left";
}

TEST_F(BakeCacheTest, ACorruptEntryIsDetectedAndRemoved) {
  BakeCache cache(dir.string());
  cache.store("k", sampleResult(16));
  const fs::path file = dir / "k.bake";
  {
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(200);
    f.put('\x7f');
  }
  EXPECT_FALSE(cache.load("k"));
  EXPECT_FALSE(fs::exists(file));
  cache.store("t", sampleResult(16));
  fs::resize_file(dir / "t.bake", 100);  // torn
  EXPECT_FALSE(cache.load("t"));
}

// An entry as a poisoned shared cache would hold it: `edit` changes the header or the values,
// then the entry's own SHA-256 is made to match again, so that only the structure can tell.
std::string poisoned(const BakeResult& r, const std::function<void(std::string&)>& edit) {
  std::string bytes = encodeBakeEntry(r);
  bytes.resize(bytes.size() - 32);
  edit(bytes);
  Sha256 sha;
  sha.update(bytes);
  return bytes + sha.digest();
}
template <typename T>
void put(std::string& bytes, size_t offset, T value) {
  std::memcpy(bytes.data() + offset, &value, sizeof value);
}
// The header's fields (bake_cache.cpp): magic 0, version 8, mode 12, resolution 16, reason 20, values 24.
constexpr size_t kModeAt = 12, kResolutionAt = 16, kValueCountAt = 24;

TEST_F(BakeCacheTest, AnEntryWhoseHashMatchesIsStillCheckedByItsStructure) {
  BakeResult vertex;
  vertex.mode = Mode::Vertex;
  vertex.vertexValues = {0.25f, 0.5f, 0.75f};
  ASSERT_TRUE(decodeBakeEntry(poisoned(vertex, [](std::string&) {})));
  EXPECT_FALSE(decodeBakeEntry(poisoned(vertex, [](std::string& b) { put<uint32_t>(b, kModeAt, 7); }))) << "unknown mode";
  EXPECT_FALSE(decodeBakeEntry(poisoned(vertex, [](std::string& b) { put<uint64_t>(b, kValueCountAt, uint64_t(1) << 62); })))
      << "valueCount * 4 wraps to the real size";
  EXPECT_FALSE(decodeBakeEntry(poisoned(vertex, [](std::string& b) { put<float>(b, b.size() - 4, NAN); }))) << "a NaN value";
  EXPECT_FALSE(decodeBakeEntry(poisoned(vertex, [](std::string& b) { put<float>(b, b.size() - 4, 7.0f); }))) << "t > 1";
  const BakeResult texture = sampleResult(16);
  EXPECT_FALSE(decodeBakeEntry(poisoned(texture, [](std::string& b) { put<uint32_t>(b, kResolutionAt, 0xFFFFFFFFu); })));
  EXPECT_FALSE(decodeBakeEntry(poisoned(texture, [](std::string& b) { put<uint32_t>(b, kResolutionAt, 8); }))) << "8^2 != 256 values";
  BakeResult empty;
  empty.mode = Mode::Texture;
  EXPECT_FALSE(decodeBakeEntry(poisoned(empty, [](std::string&) {}))) << "resolution 0, no values: below baking.md's range";
}

TEST_F(BakeCacheTest, AnEntryMustBeOneItsSettingsCouldHaveBakedForItsMesh) {
  Mesh mesh;
  mesh.positions.resize(3);
  BakeResult r;
  r.mode = Mode::Vertex;
  r.vertexValues = {0.5f, 0.5f, 0.5f};
  const Settings vertex{Mode::Vertex}, texture{Mode::Texture}, automatic{Mode::Auto};
  EXPECT_TRUE(entryFits(r, mesh, vertex));
  EXPECT_TRUE(entryFits(r, mesh, automatic));
  EXPECT_FALSE(entryFits(r, mesh, texture));
  for (size_t n : {0, 1, 4}) {
    r.vertexValues.assign(n, 0.5f);
    EXPECT_FALSE(entryFits(r, mesh, vertex)) << n << " values";
  }
  const BakeResult map = sampleResult(16);
  Settings sixteen{Mode::Texture};
  sixteen.resolution = 16;
  EXPECT_TRUE(entryFits(map, mesh, sixteen));
  EXPECT_FALSE(entryFits(map, mesh, texture)) << "512 asked for, 16 held";
  EXPECT_FALSE(entryFits(map, mesh, vertex));
}

// The transmittance law's three channels: kept whole, and an entry of another law never fits.
TEST_F(BakeCacheTest, ThreeChannelEntriesRoundTripAndFitOnlyTheirLaw) {
  BakeResult rgb = sampleResult(16);
  rgb.channels = 3;
  for (int c = 1; c < 3; ++c)
    for (int i = 0; i < 16 * 16; ++i) rgb.map.push_back(float(c) / 4);
  const auto back = decodeBakeEntry(encodeBakeEntry(rgb));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->channels, 3);
  EXPECT_EQ(back->map, rgb.map);
  Settings transmittance{Mode::Texture};
  transmittance.resolution = 16;
  transmittance.law = Law::Transmittance;
  Settings occlusion = transmittance;
  occlusion.law = Law::Occlusion;
  const Mesh mesh;
  EXPECT_TRUE(entryFits(*back, mesh, transmittance));
  EXPECT_FALSE(entryFits(*back, mesh, occlusion));
  EXPECT_FALSE(entryFits(sampleResult(16), mesh, transmittance));
  rgb.map.pop_back();  // a value short of three whole channels
  EXPECT_FALSE(decodeBakeEntry(encodeBakeEntry(rgb)));
}

TEST_F(BakeCacheTest, EvictsTheLeastRecentlyUsedBeyondItsBound) {
  const uint64_t entry = 64 * 64 * 4 + 200;
  BakeCache cache(dir.string(), 3 * entry);
  cache.store("a", sampleResult(64));
  cache.store("b", sampleResult(64));
  cache.store("c", sampleResult(64));
  // Make "a" the oldest on disk, then use it: "b" becomes the least recently used.
  fs::last_write_time(dir / "a.bake", fs::file_time_type::clock::now() - std::chrono::hours(2));
  fs::last_write_time(dir / "b.bake", fs::file_time_type::clock::now() - std::chrono::hours(1));
  ASSERT_TRUE(cache.load("a"));
  cache.store("d", sampleResult(64));
  EXPECT_TRUE(fs::exists(dir / "a.bake"));
  EXPECT_FALSE(fs::exists(dir / "b.bake"));
  EXPECT_TRUE(fs::exists(dir / "d.bake"));
}

TEST(CacheKey, EverySettingAndTheGeometryChangeTheKey) {
  Settings s;
  const std::string base = cacheKey("geo", 0, s);
  EXPECT_EQ(base, cacheKey("geo", 0, s));
  EXPECT_NE(base, cacheKey("geo2", 0, s));
  EXPECT_NE(base, cacheKey("geo", 1, s));
  Settings t = s;
  t.samples = 65;
  EXPECT_NE(base, cacheKey("geo", 0, t));
  t = s;
  t.maxDistance = 1e-4;
  Settings u = s;
  u.maxDistance = 1.00000001e-4;
  EXPECT_NE(cacheKey("geo", 0, t), cacheKey("geo", 0, u));
  t = s;
  t.seed = 3;
  EXPECT_NE(base, cacheKey("geo", 0, t));
}

// A setting added to the table (bake_settings.h) but not to the key would let two different
// bakes share an entry: each one a user may set changes the key, another value of its own kind
// (the mean free path under the law that reads it).
TEST(CacheKey, EachSettingOfTheTableChangesTheKey) {
  Settings base;
  base.law = Law::Transmittance;
  for (const SettingDescription& d : userSettings()) {
    SCOPED_TRACE(std::string(d.name));
    nlohmann::json other;
    switch (d.kind) {
      case SettingKind::Integer: other = d.get(base) == nlohmann::json(d.min) ? d.max : d.min; break;
      case SettingKind::Length: other = 0.5; break;
      case SettingKind::Lengths: other = {1, 2, 3}; break;
      case SettingKind::Choice: other = d.get(base) == nlohmann::json(d.choices[0]) ? d.choices[1] : d.choices[0]; break;
    }
    Settings changed = base;
    d.set(changed, other);
    ASSERT_NE(changed, base);
    EXPECT_NE(cacheKey("geo", 0, changed), cacheKey("geo", 0, base));
  }
}

}  // namespace
}  // namespace lucent::bake
