#include "model_store.h"

#include "content_hash.h"
#include "core/error.h"

namespace lucent {

std::string StoredModel::id() const {
  Sha256 h;
  h.update(name);
  h.update("\0", 1);
  h.update(sha256Hex(bytes.data(), bytes.size()));
  h.update(files.contentHash(""));  // every other file, a part named as the model included
  return h.hex();
}

std::string ModelStore::insert(std::shared_ptr<const StoredModel> model) {
  std::string id = model->id();
  const uint64_t bytes = model->bytes.size() + model->files.bytes();
  if (!models_.insert(id, std::move(model), bytes))
    throw InputError("", "the model and its files are " + std::to_string(bytes) + " bytes; this service's model store keeps " +
                             std::to_string(maxBytes_) + " (--model-store-bytes)",
                     InputErrorKind::TooLarge);
  return id;
}

}  // namespace lucent
