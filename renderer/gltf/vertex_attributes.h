#pragma once
// A glTF primitive's vertex attributes as the loader reads them: floats, `count` vertices,
// each attribute empty where the primitive has none (glTF 2.0 section 3.7.2.1).
#include <cstddef>
#include <vector>

namespace lucent {

struct VertexAttributes {
  size_t count = 0;
  std::vector<float> position, normal, tangent, uv0, uv1, color, thickness;  // 3, 3, 4, 2, 2, 4, 3 a vertex
};

}  // namespace lucent
