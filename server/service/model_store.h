#pragma once
// ModelStore: models uploaded once (POST /v1/models) and named by id in later renders
// ({"model": {"id": ...}}), so that a material preview sends only its scene JSON a frame.
// The id is the content's: the SHA-256 of the model file and every file uploaded with it,
// so the same upload always gets the same id. Least-recently-used, bounded in bytes: an id
// it has evicted is unknown again, and the client uploads once more.
#include <memory>
#include <string>
#include <vector>

#include "service/bytes_bounded_cache.h"
#include "service/uploaded_files.h"

namespace lucent {

struct StoredModel {
  std::string name;            // the model file's, as uploaded (model.glb, scene.gltf)
  std::vector<uint8_t> bytes;  // the model file
  UploadedFiles files;         // every other file uploaded with it (buffers, images)

  std::string id() const;  // 64 hex digits, of the name and bytes of every file
};

class ModelStore {
 public:
  explicit ModelStore(uint64_t maxBytes) : maxBytes_(maxBytes), models_(maxBytes) {}
  // InputError (413) when the store cannot hold `model` (larger than its bound, or the store is
  // off): checked before the model is loaded, so that an upload that cannot be kept costs nothing.
  void requireRoomFor(const StoredModel& model) const;
  // Keeps `model` under `id` (its id(), which the caller has already computed: the hash reads
  // every byte); one the store cannot hold is not kept (requireRoomFor says so first).
  void insert(const std::string& id, std::shared_ptr<const StoredModel> model);
  std::shared_ptr<const StoredModel> find(const std::string& id) { return models_.find(id); }
  uint64_t bytes() const { return models_.bytes(); }

 private:
  uint64_t maxBytes_;
  BytesBoundedCache<StoredModel> models_;
};

}  // namespace lucent
