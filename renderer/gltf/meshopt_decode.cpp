#include "gltf/meshopt_decode.h"

#include <meshoptimizer.h>

namespace lucent {
namespace {

using nlohmann::json;
constexpr const char* kExtension = "EXT_meshopt_compression";

// Decodes one compressed view (the extension's object `ext`, at pointer `at`) to the end of
// the binary chunk; returns the offset there.
size_t decodeView(const json& ext, const std::string& at, GltfRewrite& gltf, uint64_t byteLength) {
  const uint64_t offset = unsignedField(ext, "byteOffset", at, 0), length = unsignedField(ext, "byteLength", at);
  const uint64_t stride = unsignedField(ext, "byteStride", at), count = unsignedField(ext, "count", at);
  const uint8_t* src = byteRange(gltf.inputBuffer(unsignedField(ext, "buffer", at), at), offset, length, at);
  const std::string mode = stringField(ext, "mode", at);
  const std::string filter = stringField(ext, "filter", at, "NONE");
  const bool attributes = mode == "ATTRIBUTES";
  if (!attributes && mode != "TRIANGLES" && mode != "INDICES") throw InputError(at + "/mode", "must be ATTRIBUTES, TRIANGLES or INDICES");
  if (attributes ? (stride == 0 || stride > 256 || stride % 4 != 0) : (stride != 2 && stride != 4))
    throw InputError(at + "/byteStride", attributes ? "must be a multiple of 4 from 4 to 256" : "must be 2 or 4 for indices");
  if (count > byteLength / stride) throw InputError(at + "/count", "count x byteStride exceeds the bufferView's byteLength");
  if (mode == "TRIANGLES" && count % 3 != 0) throw InputError(at + "/count", "TRIANGLES data must hold whole triangles");
  if (!attributes && filter != "NONE") throw InputError(at + "/filter", "only ATTRIBUTES data may be filtered");

  const size_t start = gltf.appendToBinary(byteLength, at);
  uint8_t* dst = gltf.binaryAt(start);
  const int result = attributes            ? meshopt_decodeVertexBuffer(dst, count, stride, src, length)
                     : mode == "TRIANGLES" ? meshopt_decodeIndexBuffer(dst, count, stride, src, length)
                                           : meshopt_decodeIndexSequence(dst, count, stride, src, length);
  if (result != 0) throw InputError(at, "the compressed " + mode + " data is corrupt (meshoptimizer's decoder refused it)");
  if (filter == "OCTAHEDRAL" && (stride == 4 || stride == 8))
    meshopt_decodeFilterOct(dst, count, stride);
  else if (filter == "QUATERNION" && stride == 8)
    meshopt_decodeFilterQuat(dst, count, stride);
  else if (filter == "EXPONENTIAL")
    meshopt_decodeFilterExp(dst, count, stride);
  else if (filter != "NONE")
    throw InputError(at + "/filter", "filter '" + filter + "' does not apply to byteStride " + std::to_string(stride));
  return start;
}

}  // namespace

void decodeMeshoptViews(GltfRewrite& gltf) {
  json& views = gltf.doc()["bufferViews"];
  for (size_t v = 0; v < views.size(); ++v) {
    json& view = views[v];
    if (!view.contains("extensions") || !view["extensions"].is_object() || !view["extensions"].contains(kExtension)) continue;
    const std::string at = gltf.name() + ": /bufferViews/" + std::to_string(v);
    const std::string extAt = at + "/extensions/" + kExtension;
    const size_t offset = decodeView(view["extensions"][kExtension], extAt, gltf, unsignedField(view, "byteLength", at));
    view["extensions"].erase(kExtension);
    if (view["extensions"].empty()) view.erase("extensions");
    view["buffer"] = 0;
    view["byteOffset"] = offset;
  }
}

}  // namespace lucent
