#pragma once
// BakeCache: baked thickness on disk, content-addressed. The key hashes the geometry that
// was baked, the material and every setting, so a hit is always the right answer. Entries
// are written to a temporary file and renamed (a crash never leaves a torn entry), carry
// the SHA-256 of their own bytes (a corrupt entry is detected, removed and rebaked), and
// are evicted least-recently-used (by modification time, refreshed on every hit) beyond a
// size bound. Safe to share between threads and processes.
#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>

#include "core/bake_settings.h"
#include "thickness_baker.h"

namespace lucent::bake {

std::string cacheKey(const std::string& geometryHash, int material, const Settings& settings);

// An entry's bytes, as the disk cache and the shared (Redis) cache hold them: a header, the
// values and a SHA-256 of both. Decoding checks the hash, then the header as a stranger's file:
// the mode, the resolution against baking.md's range, every size without wrapping, and every
// value in [0, 1]; nullopt for bytes that are torn, corrupt, hostile or of another version.
std::string encodeBakeEntry(const BakeResult& result);
std::optional<BakeResult> decodeBakeEntry(const std::string& bytes);

// The most bytes an entry baked with `settings` for a mesh of `vertexCount` vertices can take:
// what a reader of a shared cache allows itself to receive.
uint64_t maxEntryBytes(const Settings& settings, size_t vertexCount);

// Whether a decoded entry is one `settings` could have baked for `mesh`: its mode, a texture at
// the resolution asked for, a value for each vertex. The key names the geometry and the
// settings, but a shared cache's writer may not have.
bool entryFits(const BakeResult& result, const Mesh& mesh, const Settings& settings);

class BakeCache {
 public:
  BakeCache(std::string directory, uint64_t maxBytes = 1ull << 30);

  std::optional<BakeResult> load(const std::string& key) const;
  void store(const std::string& key, const BakeResult& result);  // failures to write are not errors: the bake stands

  const std::string& directory() const { return directory_; }
  uint64_t bytes() const { return bytes_; }  // on disk, as of the last store

 private:
  void evict();
  std::string path(const std::string& key) const;

  std::string directory_;
  uint64_t maxBytes_;
  std::atomic<uint64_t> bytes_{0};
  std::mutex mutex_;
};

}  // namespace lucent::bake
