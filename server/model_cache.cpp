#include "model_cache.h"

#include "core/recently_used.h"

namespace lucent {

uint64_t ModelCache::footprint(const Model& m) {
  uint64_t bytes = m.vertices.size() * sizeof(Vertex) + m.vertexSource.size() * 4 + m.indices.size() * 4 +
                   m.primitives.size() * sizeof(Primitive) + m.materials.size() * sizeof(Material);
  for (const ModelImage& image : m.images) bytes += image.encoded.size();
  return bytes;
}

std::shared_ptr<const Model> ModelCache::find(const std::string& key) {
  std::lock_guard lock(mutex_);
  const Entry* hit = findAndRaise(entries_, [&](const Entry& e) { return e.key == key; });
  return hit ? hit->model : nullptr;
}

void ModelCache::insert(const std::string& key, std::shared_ptr<const Model> model) {
  const uint64_t bytes = footprint(*model);
  std::lock_guard lock(mutex_);
  if (bytes > maxBytes_) return;  // would evict everything and still not fit
  for (const Entry& e : entries_)
    if (e.key == key) return;  // two workers loaded the same upload at once: keep the first
  entries_.push_front({key, std::move(model), bytes});
  bytes_ += bytes;
  while (bytes_ > maxBytes_) {
    bytes_ -= entries_.back().bytes;
    entries_.pop_back();
  }
}

uint64_t ModelCache::bytes() const {
  std::lock_guard lock(mutex_);
  return bytes_;
}

}  // namespace lucent
