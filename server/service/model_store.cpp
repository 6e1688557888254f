#include "service/model_store.h"

#include "core/content_hash.h"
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

namespace {

uint64_t bytesOf(const StoredModel& m) { return m.bytes.size() + m.files.bytes(); }

}  // namespace

void ModelStore::requireRoomFor(const StoredModel& model) const {
  if (bytesOf(model) > maxBytes_)
    throw InputError("",
                     "the model and its files are " + std::to_string(bytesOf(model)) + " bytes; this service's model store keeps " +
                         std::to_string(maxBytes_) + " (--model-store-bytes)",
                     InputErrorKind::TooLarge);
}

void ModelStore::insert(const std::string& id, std::shared_ptr<const StoredModel> model) {
  const uint64_t bytes = bytesOf(*model);
  models_.insert(id, std::move(model), bytes);
}

}  // namespace lucent
