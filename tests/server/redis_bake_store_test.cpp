// RedisBakeStore against a real redis-server on loopback: entries round-trip, a corrupt or
// torn value is a miss, and a server that goes away mid-run costs a miss, not a failure, and
// is used again once it is back.
#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "core/error.h"
#include "redis_bake_store.h"
#include "redis_server.h"

namespace lucent {
namespace {

bake::BakeResult sample() {
  bake::BakeResult r;
  r.mode = bake::Mode::Vertex;
  r.reason = "no UVs";
  for (int i = 0; i < 1000; ++i) r.vertexValues.push_back(float(i) / 1000);
  return r;
}

TEST(RedisBakeStore, AnEntryRoundTrips) {
  test::RedisServer redis;
  ASSERT_TRUE(redis.running());
  RedisBakeStore store(redis.address(), "--bake-redis");
  EXPECT_FALSE(store.load("k"));
  store.store("k", sample());
  const auto back = store.load("k");
  ASSERT_TRUE(back);
  EXPECT_EQ(back->vertexValues, sample().vertexValues);
  EXPECT_EQ(back->reason, "no UVs");
  EXPECT_EQ(store.errors(), 0u);
}

TEST(RedisBakeStore, ACorruptValueIsAMiss) {
  test::RedisServer redis;
  RedisBakeStore store(redis.address(), "--bake-redis");
  store.store("k", sample());
  redis.cli("SETRANGE lucent:bake:k 100 XXXX");  // a flipped run of bytes: the hash no longer holds
  EXPECT_FALSE(store.load("k"));
  redis.cli("SET lucent:bake:k short");
  EXPECT_FALSE(store.load("k"));
  EXPECT_EQ(store.errors(), 0u) << "a bad value is a miss, not a failure of the server";
}

TEST(RedisBakeStore, AServerThatGoesAwayIsAMissAndIsUsedAgainWhenBack) {
  test::RedisServer redis;
  RedisBakeStore store(redis.address(), "--bake-redis");
  store.store("k", sample());
  redis.stop();
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(store.load("k"));
  store.store("j", sample());  // no throw
  EXPECT_FALSE(store.load("k"));  // within the second after a failure: not even tried
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
  EXPECT_GE(store.errors(), 1u);
  redis.start();
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  store.store("k", sample());
  EXPECT_TRUE(store.load("k"));
}

TEST(RedisBakeStore, AnAddressThatIsNotHostAndPortIsRefused) {
  EXPECT_THROW(RedisBakeStore("localhost", "--bake-redis"), InputError);
  EXPECT_THROW(RedisBakeStore("localhost:0", "--bake-redis"), InputError);
  EXPECT_THROW(RedisBakeStore(":6379", "--bake-redis"), InputError);
}

}  // namespace
}  // namespace lucent
