#pragma once
// ModelCache: parsed models by the content hash of the bytes they were loaded from (the
// model file and every other uploaded file it may name), least-recently-used, bounded in
// bytes. A hit hands back the same Model object, so the renderer's GPU scene and the
// baked copies made for it are reused too: no parse, no decode, no upload, no bake.
#include <cstdint>
#include <list>
#include <memory>
#include <mutex>
#include <string>

#include "model/model.h"

namespace lucent {

class ModelCache {
 public:
  explicit ModelCache(uint64_t maxBytes) : maxBytes_(maxBytes) {}

  std::shared_ptr<const Model> find(const std::string& key);
  void insert(const std::string& key, std::shared_ptr<const Model> model);
  uint64_t bytes() const;

  static uint64_t footprint(const Model& model);  // what it holds in memory, roughly

 private:
  struct Entry {
    std::string key;
    std::shared_ptr<const Model> model;
    uint64_t bytes;
  };
  uint64_t maxBytes_, bytes_ = 0;
  std::list<Entry> entries_;  // most recent first
  mutable std::mutex mutex_;
};

}  // namespace lucent
