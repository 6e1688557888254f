#include "model_store.h"

#include "content_hash.h"

namespace lucent {

std::string StoredModel::id() const {
  Sha256 h;
  h.update(name);
  h.update("\0", 1);
  h.update(sha256Hex(bytes.data(), bytes.size()));
  h.update(files.contentHash(name));
  return h.hex();
}

std::string ModelStore::insert(std::shared_ptr<const StoredModel> model) {
  std::string id = model->id();
  const uint64_t bytes = model->bytes.size() + model->files.bytes();
  models_.insert(id, std::move(model), bytes);
  return id;
}

}  // namespace lucent
