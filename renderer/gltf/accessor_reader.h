#pragma once
// Reading glTF accessors (glTF 2.0 section 3.6): every element a read touches is first proven
// inside its buffer view and its buffer, with bounds computed without wrapping
// (core/checked_math.h), so that a hostile file can name any offset, stride or count.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <tiny_gltf.h>

namespace lucent {

// The bytes of buffer view `viewIndex`, proven inside its buffer: the one way any consumer of
// the model (accessors, images) reaches a buffer view. InputError at "name: pointer" otherwise.
std::span<const uint8_t> bufferViewBytes(const tinygltf::Model& gltf, int viewIndex, const std::string& name, const std::string& pointer);

class AccessorReader {
 public:
  // `name` is the model's, for errors ("bunny.glb: /accessors/3 ...").
  AccessorReader(const tinygltf::Model& gltf, const std::string& name) : g_(gltf), name_(name) {}

  // The accessor at `index`; InputError at `at` (the pointer that named it) if there is none.
  const tinygltf::Accessor& accessor(int index, const std::string& at) const;
  // The accessor as `components` floats an element (missing ones 0), integer types normalised
  // where the accessor says so, sparse substitutions applied.
  std::vector<float> readFloats(int accessorIndex, int components, const std::string& at) const;
  // The primitive's indices, each checked against `vertexCount`; 0..vertexCount-1 without.
  std::vector<uint32_t> readIndices(const tinygltf::Primitive& p, size_t vertexCount, const std::string& at) const;

 private:
  struct ViewBytes {
    const uint8_t* data;
    size_t stride;
  };
  std::string where(const std::string& pointer) const;
  void applySparse(const tinygltf::Accessor& a, int components, std::vector<float>& out, const std::string& pointer) const;
  ViewBytes viewBytes(int viewIndex, uint64_t offset, uint64_t count, uint64_t elementSize, const std::string& pointer) const;
  static float component(const uint8_t* p, int type, bool normalized);
  static uint32_t integer(const uint8_t* p, int type);

  const tinygltf::Model& g_;
  std::string name_;
};

// Triangle lists from lists, strips and fans (glTF 2.0 section 3.7.2.1), in `mode`'s winding.
std::vector<uint32_t> triangulate(const std::vector<uint32_t>& in, int mode);

// Segment lists (pairs of indices) from lines, line loops and line strips (the same section).
std::vector<uint32_t> lineSegments(const std::vector<uint32_t>& in, int mode);

// What a primitive of `mode` with `indexCount` indices draws: triangles, segments or points.
uint64_t elementCount(int mode, uint64_t indexCount);

}  // namespace lucent
