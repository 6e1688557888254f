#include "gltf/draco_decode.h"

#include <algorithm>
#include <limits>

#include <draco/compression/decode.h>
#include <tiny_gltf.h>

namespace lucent {
namespace {

using nlohmann::json;
constexpr const char* kExtension = "KHR_draco_mesh_compression";

int componentCount(const json& accessor, const std::string& at) {
  const std::string type = stringField(accessor, "type", at, "");
  return type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3 : type == "VEC4" ? 4 : 0;
}

// Bytes of a glTF component type; 0 for none.
int componentSize(uint64_t componentType) {
  return componentType > std::numeric_limits<uint32_t>::max()
             ? 0
             : std::max(0, tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(componentType)));
}

json& accessorAt(GltfRewrite& gltf, const json& index, const std::string& at) {
  json& accessors = gltf.doc()["accessors"];
  if (!index.is_number_unsigned() || !accessors.is_array() || index.get<uint64_t>() >= accessors.size())
    throw InputError(at, "names no accessor");
  return accessors[index.get<uint64_t>()];
}

// Points `accessor` at a new view of `bytes` bytes; returns where its data goes.
uint8_t* retarget(GltfRewrite& gltf, json& accessor, uint64_t count, uint64_t bytes, const std::string& at) {
  const uint64_t view = gltf.appendView(bytes, at);
  accessor["bufferView"] = view;
  accessor["byteOffset"] = 0;
  accessor["count"] = count;
  accessor.erase("sparse");
  return gltf.binaryAt(gltf.doc()["bufferViews"][view]["byteOffset"].get<size_t>());
}

template <typename T>
void writeIndices(const draco::Mesh& mesh, uint8_t* out) {
  T* dst = reinterpret_cast<T*>(out);
  for (draco::FaceIndex f(0); f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) *dst++ = static_cast<T>(mesh.face(f)[k].value());
}

void decodeIndices(GltfRewrite& gltf, const draco::Mesh& mesh, json& accessor, const std::string& at) {
  // A mesh of more points than the accessor's type can index is given 32-bit indices.
  uint64_t type = unsignedField(accessor, "componentType", at, 5125);
  if (type != 5121 && type != 5123 && type != 5125) throw InputError(at, "the indices accessor's componentType is not an unsigned integer");
  if (mesh.num_points() > (type == 5121 ? 0xffu : type == 5123 ? 0xffffu : 0xffffffffu)) type = 5125;
  accessor["componentType"] = type;
  const uint64_t count = uint64_t(mesh.num_faces()) * 3;
  uint8_t* out = retarget(gltf, accessor, count, count * componentSize(type), at);
  if (type == 5121)
    writeIndices<uint8_t>(mesh, out);
  else if (type == 5123)
    writeIndices<uint16_t>(mesh, out);
  else
    writeIndices<uint32_t>(mesh, out);
}

// Writes the values and sets the accessor's min and max to theirs: the encoder's bounds are
// often those of its quantisation grid, which the decoded data need not reach.
template <typename T>
bool writePoints(const draco::PointAttribute& attribute, uint32_t points, int components, uint8_t* out, json& accessor) {
  T* dst = reinterpret_cast<T*>(out);
  for (draco::PointIndex p(0); p < points; ++p)
    if (!attribute.ConvertValue<T>(attribute.mapped_index(p), static_cast<int8_t>(components), dst + size_t(p.value()) * components))
      return false;
  if (points == 0) return true;
  json min = json::array(), max = json::array();
  for (int c = 0; c < components; ++c) {
    T lo = dst[c], hi = dst[c];
    for (uint32_t p = 1; p < points; ++p) {
      lo = std::min(lo, dst[size_t(p) * components + c]);
      hi = std::max(hi, dst[size_t(p) * components + c]);
    }
    min.push_back(lo);
    max.push_back(hi);
  }
  accessor["min"] = min;
  accessor["max"] = max;
  return true;
}

// The Draco attribute's value at every point, as the accessor's type and component type.
void decodeAttribute(GltfRewrite& gltf, const draco::PointAttribute& attribute, uint32_t points, json& accessor, const std::string& at) {
  const int components = componentCount(accessor, at);
  const uint64_t type = unsignedField(accessor, "componentType", at, 0);
  if (components == 0 || componentSize(type) == 0) throw InputError(at, "its accessor's type or componentType is not one Draco can fill");
  uint8_t* out = retarget(gltf, accessor, points, uint64_t(points) * components * componentSize(type), at);
  bool ok = false;
  switch (type) {
    case 5120: ok = writePoints<int8_t>(attribute, points, components, out, accessor); break;
    case 5121: ok = writePoints<uint8_t>(attribute, points, components, out, accessor); break;
    case 5122: ok = writePoints<int16_t>(attribute, points, components, out, accessor); break;
    case 5123: ok = writePoints<uint16_t>(attribute, points, components, out, accessor); break;
    case 5125: ok = writePoints<uint32_t>(attribute, points, components, out, accessor); break;
    case 5126: ok = writePoints<float>(attribute, points, components, out, accessor); break;
  }
  if (!ok) throw InputError(at, "the Draco attribute cannot be converted to its accessor's type");
}

void decodePrimitive(GltfRewrite& gltf, json& primitive, const std::string& at) {
  const json& ext = primitive["extensions"][kExtension];
  const std::string extAt = at + "/extensions/" + kExtension;
  if (unsignedField(primitive, "mode", at, 4) != 4) throw InputError(at + "/mode", "a Draco primitive must be a triangle list (mode 4)");
  if (!primitive.contains("indices")) throw InputError(at, "a Draco primitive needs its 'indices' accessor");
  const std::vector<uint8_t> bytes = gltf.viewBytes(unsignedField(ext, "bufferView", extAt), extAt);
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
  if (!decoded.ok() || !decoded.value()) throw InputError(extAt, "the Draco data is corrupt: " + decoded.status().error_msg_string());
  const draco::Mesh& mesh = *decoded.value();

  decodeIndices(gltf, mesh, accessorAt(gltf, primitive["indices"], at + "/indices"), at + "/indices");
  if (!ext.contains("attributes") || !ext["attributes"].is_object()) throw InputError(extAt + "/attributes", "must be an object");
  for (const auto& [semantic, id] : ext["attributes"].items()) {
    const std::string attributeAt = extAt + "/attributes/" + semantic;
    if (!primitive.contains("attributes") || !primitive["attributes"].contains(semantic))
      throw InputError(attributeAt, "the primitive has no " + semantic + " accessor to decode into");
    const draco::PointAttribute* attribute = id.is_number_unsigned() && id.get<uint64_t>() <= std::numeric_limits<uint32_t>::max()
                                                 ? mesh.GetAttributeByUniqueId(id.get<uint32_t>())
                                                 : nullptr;
    if (!attribute) throw InputError(attributeAt, "names no attribute of the Draco mesh");
    decodeAttribute(gltf, *attribute, mesh.num_points(), accessorAt(gltf, primitive["attributes"][semantic], attributeAt), attributeAt);
  }
  primitive["extensions"].erase(kExtension);
  if (primitive["extensions"].empty()) primitive.erase("extensions");
}

}  // namespace

void decodeDracoPrimitives(GltfRewrite& gltf) {
  if (!gltf.doc().contains("meshes") || !gltf.doc()["meshes"].is_array()) return;
  json& meshes = gltf.doc()["meshes"];
  for (size_t m = 0; m < meshes.size(); ++m) {
    if (!meshes[m].is_object() || !meshes[m].contains("primitives") || !meshes[m]["primitives"].is_array()) continue;
    json& primitives = meshes[m]["primitives"];
    for (size_t p = 0; p < primitives.size(); ++p) {
      json& primitive = primitives[p];
      if (primitive.is_object() && primitive.contains("extensions") && primitive["extensions"].is_object() &&
          primitive["extensions"].contains(kExtension))
        decodePrimitive(gltf, primitive, gltf.name() + ": /meshes/" + std::to_string(m) + "/primitives/" + std::to_string(p));
    }
  }
}

}  // namespace lucent
