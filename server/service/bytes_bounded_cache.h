#pragma once
// BytesBoundedCache: shared values by string key, least-recently-used, bounded in bytes (each
// value's size given when it is inserted), safe to use from several workers at once. The
// model cache (parsed models) and the model store (uploaded files) are two of them.
#include <cstdint>
#include <list>
#include <memory>
#include <mutex>
#include <string>

#include "core/invariant.h"
#include "core/recently_used.h"

namespace lucent {

template <typename T>
class BytesBoundedCache {
 public:
  explicit BytesBoundedCache(uint64_t maxBytes) : maxBytes_(maxBytes) {}

  // The value, now the most recently used; null if absent (never inserted, or evicted).
  std::shared_ptr<const T> find(const std::string& key) {
    std::lock_guard lock(mutex_);
    const Entry* hit = findAndRaise(entries_, [&](const Entry& e) { return e.key == key; });
    return hit ? hit->value : nullptr;
  }

  // Evicts the least recently used until the new value fits. Returns whether the value is
  // kept: one larger than the bound is not. A key already present keeps its first value (two
  // workers loaded the same upload at once), now the most recently used.
  bool insert(const std::string& key, std::shared_ptr<const T> value, uint64_t bytes) {
    std::lock_guard lock(mutex_);
    if (bytes > maxBytes_) return false;
    if (findAndRaise(entries_, [&](const Entry& e) { return e.key == key; })) return true;
    entries_.push_front({key, std::move(value), bytes});
    bytes_ += bytes;
    while (bytes_ > maxBytes_) {
      LUCENT_CHECK(!entries_.empty() && bytes_ >= entries_.back().bytes, "the bytes counted are the entries' sum");
      bytes_ -= entries_.back().bytes;
      entries_.pop_back();
    }
    return true;
  }

  uint64_t bytes() const {
    std::lock_guard lock(mutex_);
    return bytes_;
  }

 private:
  struct Entry {
    std::string key;
    std::shared_ptr<const T> value;
    uint64_t bytes;
  };
  uint64_t maxBytes_, bytes_ = 0;
  std::list<Entry> entries_;  // most recent first
  mutable std::mutex mutex_;
};

}  // namespace lucent
