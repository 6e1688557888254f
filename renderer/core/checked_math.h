#pragma once
// Overflow-safe arithmetic for every offset, length, stride and count read from a file. A
// glTF may say anything: a byteOffset of 2^64 - 16 turns `offset + length <= size` into a
// check that passes, so every bound is computed here, where a wrap is an answer, not a
// surprise.
#include <cstdint>
#include <optional>

namespace lucent {

// a + b and a * b, or nothing when the result does not fit in 64 bits.
inline std::optional<uint64_t> checkedAdd(uint64_t a, uint64_t b) {
  uint64_t r;
  if (__builtin_add_overflow(a, b, &r)) return std::nullopt;
  return r;
}
inline std::optional<uint64_t> checkedMul(uint64_t a, uint64_t b) {
  uint64_t r;
  if (__builtin_mul_overflow(a, b, &r)) return std::nullopt;
  return r;
}

// Whether the bytes [offset, offset + length) lie inside [0, size).
inline bool insideRange(uint64_t offset, uint64_t length, uint64_t size) { return offset <= size && length <= size - offset; }

// The bytes `count` elements of `elementSize` span when each starts `stride` after the last:
// stride * (count - 1) + elementSize (0 for no elements), or nothing past 2^64.
inline std::optional<uint64_t> stridedExtent(uint64_t count, uint64_t stride, uint64_t elementSize) {
  if (count == 0) return 0;
  const std::optional<uint64_t> steps = checkedMul(count - 1, stride);
  return steps ? checkedAdd(*steps, elementSize) : std::nullopt;
}

}  // namespace lucent
