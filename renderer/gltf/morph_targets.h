#pragma once
// Morph targets (glTF 2.0 section 3.7.2.2): a primitive's vertices moved by its targets'
// POSITION, NORMAL and TANGENT deltas, each times its weight.
#include <span>
#include <string>

#include <tiny_gltf.h>

#include "gltf/accessor_reader.h"
#include "gltf/vertex_attributes.h"

namespace lucent {

// The target attributes a morph moves, each a VEC3 delta to the primitive's attribute of that
// name (`stride` floats a vertex there: TANGENT's w, the handedness, stays); a target's others
// (TEXCOORD_n, COLOR_n) are not drawn.
struct MorphedAttribute {
  const char* name;
  std::vector<float> VertexAttributes::*values;
  size_t stride;
};
inline constexpr MorphedAttribute kMorphedAttributes[] = {
    {"POSITION", &VertexAttributes::position, 3}, {"NORMAL", &VertexAttributes::normal, 3}, {"TANGENT", &VertexAttributes::tangent, 4}};

// Whether target `k` moves anything at `weights` (a weight of 0 is not read).
inline bool targetMoves(std::span<const double> weights, size_t k) { return k < weights.size() && weights[k] != 0; }

// `a` plus each moving target's deltas times its weight, for the attributes `a` has; every
// delta accessor's count checked against POSITION's. InputError at "name: at/targets/k/..."
// otherwise.
void applyMorphTargets(VertexAttributes& a, const tinygltf::Primitive& p, std::span<const double> weights, const AccessorReader& accessors,
                       const std::string& name, const std::string& at);

}  // namespace lucent
