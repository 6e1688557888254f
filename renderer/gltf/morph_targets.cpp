#include "gltf/morph_targets.h"

#include "core/error.h"

namespace lucent {

void applyMorphTargets(VertexAttributes& a, const tinygltf::Primitive& p, std::span<const double> weights, const AccessorReader& accessors,
                       const std::string& name, const std::string& at) {
  for (size_t k = 0; k < p.targets.size(); ++k) {
    if (!targetMoves(weights, k)) continue;
    const float w = static_cast<float>(weights[k]);
    for (const MorphedAttribute& attribute : kMorphedAttributes) {
      const auto it = p.targets[k].find(attribute.name);
      std::vector<float>& values = a.*attribute.values;
      if (it == p.targets[k].end() || values.empty()) continue;
      const std::string here = at + "/targets/" + std::to_string(k) + "/" + attribute.name;
      if (accessors.accessor(it->second, here).count != a.count) throw InputError(name + ": " + here, "count differs from POSITION's");
      const std::vector<float> delta = accessors.readFloats(it->second, 3, here);
      for (size_t i = 0; i < a.count; ++i)
        for (size_t c = 0; c < 3; ++c) values[i * attribute.stride + c] += w * delta[i * 3 + c];
    }
  }
}

}  // namespace lucent
