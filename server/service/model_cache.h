#pragma once
// ModelCache: parsed models by the content hash of the bytes they were loaded from (the
// model file and every other uploaded file it may name), least-recently-used, bounded in
// bytes. A hit hands back the same Model object, so the renderer's GPU scene and the
// baked copies made for it are reused too: no parse, no decode, no upload, no bake.
#include "model/model.h"
#include "service/bytes_bounded_cache.h"

namespace lucent {

class ModelCache : public BytesBoundedCache<Model> {
 public:
  using BytesBoundedCache::BytesBoundedCache;
  void insert(const std::string& key, std::shared_ptr<const Model> model) {
    const uint64_t bytes = footprint(*model);
    BytesBoundedCache::insert(key, std::move(model), bytes);
  }

  static uint64_t footprint(const Model& model);  // what it holds in memory, roughly
};

}  // namespace lucent
