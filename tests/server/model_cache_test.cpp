// ModelCache on its own: hits hand back the same Model, the least recently used is evicted
// past the byte bound, and a model larger than the whole cache is not kept.
#include <gtest/gtest.h>

#include "service/model_cache.h"

namespace lucent {
namespace {

std::shared_ptr<const Model> modelOfVertices(size_t n) {
  auto m = std::make_shared<Model>();
  m->vertices.resize(n);
  return m;
}

TEST(ModelCache, AHitIsTheSameModel) {
  ModelCache cache(1 << 20);
  const auto m = modelOfVertices(10);
  cache.insert("a", m);
  EXPECT_EQ(cache.find("a"), m);
  EXPECT_EQ(cache.find("b"), nullptr);
}

TEST(ModelCache, EvictsTheLeastRecentlyUsedPastItsBound) {
  const uint64_t one = ModelCache::footprint(*modelOfVertices(100));
  ModelCache cache(2 * one);
  cache.insert("a", modelOfVertices(100));
  cache.insert("b", modelOfVertices(100));
  ASSERT_NE(cache.find("a"), nullptr);  // a is now the most recent
  cache.insert("c", modelOfVertices(100));
  EXPECT_NE(cache.find("a"), nullptr);
  EXPECT_EQ(cache.find("b"), nullptr);
  EXPECT_NE(cache.find("c"), nullptr);
  EXPECT_EQ(cache.bytes(), 2 * one);
}

TEST(ModelCache, AModelLargerThanTheCacheIsNotKept) {
  ModelCache cache(ModelCache::footprint(*modelOfVertices(10)));
  cache.insert("small", modelOfVertices(10));
  cache.insert("big", modelOfVertices(1000));
  EXPECT_EQ(cache.find("big"), nullptr);
  EXPECT_NE(cache.find("small"), nullptr) << "nothing was evicted for it";
}

TEST(ModelCache, TheSameKeyTwiceKeepsTheFirst) {
  ModelCache cache(1 << 20);
  const auto first = modelOfVertices(10);
  cache.insert("a", first);
  cache.insert("a", modelOfVertices(10));
  EXPECT_EQ(cache.find("a"), first);
  EXPECT_EQ(cache.bytes(), ModelCache::footprint(*first));
}

}  // namespace
}  // namespace lucent
