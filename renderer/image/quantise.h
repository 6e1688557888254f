#pragma once
// Float pixels to the integers of an 8- or 16-bit file: clamped to [0, 1], rounded to nearest,
// NaN to 0. Shared by the PNG encoder and the OpenImageIO module, so that every format
// quantises alike (OpenImageIO's own conversion also cost three times the PNG encode).
#include <cstddef>
#include <limits>
#include <vector>

namespace lucent {

template <typename T>
std::vector<T> quantised(const float* values, size_t count) {
  constexpr float top = static_cast<float>(std::numeric_limits<T>::max());
  std::vector<T> out(count);
  for (size_t i = 0; i < count; ++i) {
    const float v = values[i] > 0.0f ? (values[i] < 1.0f ? values[i] : 1.0f) : 0.0f;
    out[i] = static_cast<T>(v * top + 0.5f);
  }
  return out;
}

}  // namespace lucent
