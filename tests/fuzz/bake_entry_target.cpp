#include "fuzz_targets.h"

#include <string>

#include "bake_cache.h"
#include "core/content_hash.h"

namespace lucent::fuzz {

// The input's bytes with their SHA-256 appended, as a writer of the shared cache would store
// them: a hash that matches is the case the entry's structure alone must defend.
void bakeEntryParser(const uint8_t* data, size_t size) {
  std::string entry(reinterpret_cast<const char*>(data), size);
  Sha256 sha;
  sha.update(entry);
  entry += sha.digest();
  const std::optional<bake::BakeResult> result = bake::decodeBakeEntry(entry);
  if (!result) return;
  bake::Mesh mesh;
  mesh.positions.resize(3);
  if (!bake::entryFits(*result, mesh, bake::Settings{bake::Mode::Vertex}) || result->mode != bake::Mode::Vertex) return;
  // What attachVertexValues reads: a value per vertex, each a fraction of rays.
  for (size_t v = 0; v < mesh.positions.size(); ++v)
    if (!(result->vertexValues[v] >= 0.0f && result->vertexValues[v] <= 1.0f)) __builtin_trap();
}

}  // namespace lucent::fuzz
