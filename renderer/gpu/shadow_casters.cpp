#include "gpu/shadow_casters.h"

#include <meshoptimizer.h>

namespace lucent {

ShadowCasters shadowCasters(const Model& model) {
  ShadowCasters out;
  std::vector<uint32_t> welded, simplified;
  for (const Primitive& p : model.primitives) {
    const uint32_t* indices = model.indices.data() + p.firstIndex;
    welded.resize(p.indexCount);
    meshopt_generateShadowIndexBuffer(welded.data(), indices, p.indexCount, model.vertices.data(), model.vertices.size(), sizeof(glm::vec3),
                                      sizeof(Vertex));
    simplified.resize(p.indexCount);
    const size_t count = meshopt_simplify(simplified.data(), welded.data(), p.indexCount, &model.vertices[0].position.x,
                                          model.vertices.size(), sizeof(Vertex), 0, kShadowCasterError, 0, nullptr);
    out.primitives.push_back({static_cast<uint32_t>(out.indices.size()), static_cast<uint32_t>(count)});
    out.indices.insert(out.indices.end(), simplified.begin(), simplified.begin() + count);
  }
  return out;
}

}  // namespace lucent
