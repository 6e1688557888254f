#pragma once
// The model's triangles as its shadow maps draw them (shading.md S1): a depth map needs
// positions alone, so vertices that differ only in normal, UV or colour are welded
// (meshoptimizer's shadow index buffer), and the welded mesh is simplified (meshopt_simplify)
// while its error stays under kShadowCasterError of each primitive's extent: about a texel of
// the default 1024 map, inside the normal offset of 1.5 texels (S3), so no acne. The
// 144k-triangle bunny casts with 11.7k (2.5e-4: 57.7k; 2e-3: 5k), and its two default maps
// cost 11 ms instead of 42 (build/bench/render_bench).
#include <cstdint>
#include <vector>

#include "model/model.h"

namespace lucent {

inline constexpr float kShadowCasterError = 1e-3f;  // of the extent of each primitive's positions

struct ShadowCasters {
  std::vector<uint32_t> indices;  // into Model::vertices
  struct Range {
    uint32_t firstIndex = 0, indexCount = 0;
  };
  std::vector<Range> primitives;  // by primitive, parallel to Model::primitives
};

ShadowCasters shadowCasters(const Model& model);

}  // namespace lucent
