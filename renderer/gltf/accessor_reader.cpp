#include "gltf/accessor_reader.h"

#include <algorithm>
#include <cstring>

#include "core/checked_math.h"
#include "core/error.h"

namespace lucent {

std::string AccessorReader::where(const std::string& pointer) const { return name_ + ": " + pointer; }

const tinygltf::Accessor& AccessorReader::accessor(int index, const std::string& at) const {
  if (index < 0 || index >= static_cast<int>(g_.accessors.size()))
    throw InputError(where(at), "accessor " + std::to_string(index) + " out of range");
  return g_.accessors[index];
}

// Reads `accessor` as `components` floats per element, normalising integer types.
// Every byte it touches is checked to lie inside its buffer view and buffer.
std::vector<float> AccessorReader::readFloats(int accessorIndex, int components, const std::string& at) const {
  const std::string pointer = "/accessors/" + std::to_string(accessorIndex);
  const tinygltf::Accessor& a = accessor(accessorIndex, at);
  const int have = tinygltf::GetNumComponentsInType(a.type);
  const int componentSize = tinygltf::GetComponentSizeInBytes(a.componentType);
  if (have <= 0 || componentSize <= 0) throw InputError(where(pointer), "unsupported accessor type");
  // chargePrimitive has held count x 4 floats to the budget: this size cannot wrap.
  std::vector<float> out(a.count * components, 0.0f);
  if (a.bufferView >= 0) {
    const ViewBytes view = viewBytes(a.bufferView, a.byteOffset, a.count, have * componentSize, pointer);
    for (size_t i = 0; i < a.count; ++i)
      for (int c = 0; c < std::min(have, components); ++c)
        out[i * components + c] = component(view.data + i * view.stride + c * componentSize, a.componentType, a.normalized);
  }
  if (a.sparse.isSparse) applySparse(a, components, out, pointer);
  return out;
}

std::vector<uint32_t> AccessorReader::readIndices(const tinygltf::Primitive& p, size_t vertexCount, const std::string& at) const {
  std::vector<uint32_t> indices;
  if (p.indices < 0) {
    indices.resize(vertexCount);
    for (size_t i = 0; i < vertexCount; ++i) indices[i] = static_cast<uint32_t>(i);
    return indices;
  }
  const std::string pointer = "/accessors/" + std::to_string(p.indices);
  const tinygltf::Accessor& a = accessor(p.indices, at + "/indices");
  const int size = tinygltf::GetComponentSizeInBytes(a.componentType);
  if (a.type != TINYGLTF_TYPE_SCALAR || size <= 0 || a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT)
    throw InputError(where(pointer), "indices must be unsigned integer scalars");
  if (a.bufferView < 0) throw InputError(where(pointer), "index accessor has no bufferView");
  const ViewBytes view = viewBytes(a.bufferView, a.byteOffset, a.count, size, pointer);
  indices.resize(a.count);
  for (size_t i = 0; i < a.count; ++i) {
    indices[i] = integer(view.data + i * view.stride, a.componentType);
    if (indices[i] >= vertexCount)
      throw InputError(where(pointer), "index " + std::to_string(indices[i]) + " at position " + std::to_string(i) +
                                           " is out of range (the primitive has " + std::to_string(vertexCount) + " vertices)");
  }
  return indices;
}

void AccessorReader::applySparse(const tinygltf::Accessor& a, int components, std::vector<float>& out, const std::string& pointer) const {
  const int have = tinygltf::GetNumComponentsInType(a.type);
  const int componentSize = tinygltf::GetComponentSizeInBytes(a.componentType);
  const int indexSize = tinygltf::GetComponentSizeInBytes(a.sparse.indices.componentType);
  if (indexSize <= 0) throw InputError(where(pointer + "/sparse/indices/componentType"), "not an unsigned integer type");
  // tinygltf keeps these three as int: a negative one must not become 2^64 - k.
  if (a.sparse.count < 0 || uint64_t(a.sparse.count) > a.count)
    throw InputError(where(pointer + "/sparse/count"), "must be 0.." + std::to_string(a.count) + " (the accessor's count)");
  if (a.sparse.indices.byteOffset < 0) throw InputError(where(pointer + "/sparse/indices/byteOffset"), "must not be negative");
  if (a.sparse.values.byteOffset < 0) throw InputError(where(pointer + "/sparse/values/byteOffset"), "must not be negative");
  const size_t n = a.sparse.count;
  const ViewBytes idx = viewBytes(a.sparse.indices.bufferView, a.sparse.indices.byteOffset, n, indexSize, pointer + "/sparse/indices");
  const ViewBytes val =
      viewBytes(a.sparse.values.bufferView, a.sparse.values.byteOffset, n, have * componentSize, pointer + "/sparse/values");
  for (size_t i = 0; i < n; ++i) {
    const uint32_t target = integer(idx.data + i * idx.stride, a.sparse.indices.componentType);
    if (target >= a.count) throw InputError(where(pointer + "/sparse"), "sparse index out of range");
    for (int c = 0; c < std::min(have, components); ++c)
      out[target * components + c] = component(val.data + i * val.stride + c * componentSize, a.componentType, a.normalized);
  }
}

std::span<const uint8_t> bufferViewBytes(const tinygltf::Model& g, int viewIndex, const std::string& name, const std::string& pointer) {
  if (viewIndex < 0 || viewIndex >= static_cast<int>(g.bufferViews.size()))
    throw InputError(name + ": " + pointer + "/bufferView", "bufferView " + std::to_string(viewIndex) + " out of range");
  const tinygltf::BufferView& v = g.bufferViews[viewIndex];
  const std::string viewAt = name + ": /bufferViews/" + std::to_string(viewIndex);
  if (v.buffer < 0 || v.buffer >= static_cast<int>(g.buffers.size())) throw InputError(viewAt + "/buffer", "buffer index out of range");
  const auto& data = g.buffers[v.buffer].data;
  if (!insideRange(v.byteOffset, v.byteLength, data.size()))
    throw InputError(viewAt, "byteOffset " + std::to_string(v.byteOffset) + " + byteLength " + std::to_string(v.byteLength) +
                                 " runs past the end of buffer " + std::to_string(v.buffer) + " (" + std::to_string(data.size()) +
                                 " bytes)");
  return {data.data() + v.byteOffset, v.byteLength};
}

// Bytes of `count` elements of `elementSize` at `offset` in a buffer view, and the stride
// between them; every bound computed without wrapping (checked_math.h).
AccessorReader::ViewBytes AccessorReader::viewBytes(int viewIndex, uint64_t offset, uint64_t count, uint64_t elementSize,
                                                    const std::string& pointer) const {
  const std::span<const uint8_t> view = bufferViewBytes(g_, viewIndex, name_, pointer);
  const uint64_t byteStride = g_.bufferViews[viewIndex].byteStride;
  const uint64_t stride = byteStride ? byteStride : elementSize;
  const std::optional<uint64_t> extent = stridedExtent(count, stride, elementSize);
  if (!extent || !insideRange(offset, *extent, view.size()))
    throw InputError(where(pointer), "byteOffset " + std::to_string(offset) + " + " + std::to_string(count) +
                                         " elements read past the end of bufferView " + std::to_string(viewIndex) + " (" +
                                         std::to_string(view.size()) + " bytes)");
  return {view.data() + offset, stride};
}

namespace {

// A value of type T at `p`, which need not be aligned.
template <typename T>
T load(const uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

}  // namespace

// glTF 2.0 section 3.11: normalized signed values map to max(c / (2^(b-1) - 1), -1).
float AccessorReader::component(const uint8_t* p, int type, bool normalized) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return load<float>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? *p / 255.0f : *p;
    case TINYGLTF_COMPONENT_TYPE_BYTE: return normalized ? std::max(load<int8_t>(p) / 127.0f, -1.0f) : load<int8_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return normalized ? load<uint16_t>(p) / 65535.0f : load<uint16_t>(p);
    case TINYGLTF_COMPONENT_TYPE_SHORT: return normalized ? std::max(load<int16_t>(p) / 32767.0f, -1.0f) : load<int16_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return static_cast<float>(load<uint32_t>(p));
    default: return 0.0f;
  }
}

uint32_t AccessorReader::integer(const uint8_t* p, int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *p;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return load<uint16_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return load<uint32_t>(p);
    default: return UINT32_MAX;
  }
}

std::vector<uint32_t> triangulate(const std::vector<uint32_t>& in, int mode) {
  if (mode == TINYGLTF_MODE_TRIANGLES) return {in.begin(), in.begin() + in.size() / 3 * 3};
  std::vector<uint32_t> out;
  for (size_t i = 2; i < in.size(); ++i) {
    if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      if (i % 2 == 0)
        out.insert(out.end(), {in[i - 2], in[i - 1], in[i]});
      else
        out.insert(out.end(), {in[i - 1], in[i - 2], in[i]});
    } else {
      out.insert(out.end(), {in[0], in[i - 1], in[i]});
    }
  }
  return out;
}

std::vector<uint32_t> lineSegments(const std::vector<uint32_t>& in, int mode) {
  if (mode == TINYGLTF_MODE_LINE) return {in.begin(), in.begin() + in.size() / 2 * 2};
  std::vector<uint32_t> out;
  for (size_t i = 1; i < in.size(); ++i) out.insert(out.end(), {in[i - 1], in[i]});
  if (mode == TINYGLTF_MODE_LINE_LOOP && in.size() > 2) out.insert(out.end(), {in.back(), in.front()});
  return out;
}

uint64_t elementCount(int mode, uint64_t indexCount) {
  switch (mode) {
    case TINYGLTF_MODE_POINTS: return indexCount;
    case TINYGLTF_MODE_LINE: return indexCount / 2;
    case TINYGLTF_MODE_LINE_LOOP: return indexCount > 2 ? indexCount : indexCount / 2;
    case TINYGLTF_MODE_LINE_STRIP: return indexCount >= 1 ? indexCount - 1 : 0;
    case TINYGLTF_MODE_TRIANGLES: return indexCount / 3;
    default: return indexCount >= 2 ? indexCount - 2 : 0;  // strips and fans
  }
}

}  // namespace lucent
