#include "service/model_cache.h"

namespace lucent {

uint64_t ModelCache::footprint(const Model& m) {
  uint64_t bytes = m.vertices.size() * sizeof(Vertex) + m.vertexSource.size() * 4 + m.indices.size() * 4 +
                   m.primitives.size() * sizeof(Primitive) + m.instances.size() * sizeof(Instance) + m.materials.size() * sizeof(Material);
  const PointsAndLines& pl = m.pointsAndLines;
  bytes += pl.vertices.size() * sizeof(Vertex) + pl.indices.size() * 4 + (pl.points.size() + pl.lines.size()) * sizeof(Primitive);
  for (const ModelImage& image : m.images) bytes += image.encoded.size();
  return bytes;
}

}  // namespace lucent
