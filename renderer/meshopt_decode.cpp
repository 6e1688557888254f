#include "meshopt_decode.h"

#include <cstring>
#include <map>

#include <meshoptimizer.h>
#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include "gltf_parse.h"

namespace lucent {
namespace {

using nlohmann::json;
constexpr const char* kExtension = "EXT_meshopt_compression";

bool usesExtension(const json& doc) {
  if (!doc.contains("extensionsUsed") || !doc["extensionsUsed"].is_array()) return false;
  for (const json& e : doc["extensionsUsed"])
    if (e == kExtension) return true;
  return false;
}

void dropExtensionName(json& doc, const char* list) {
  if (!doc.contains(list) || !doc[list].is_array()) return;
  json kept = json::array();
  for (const json& e : doc[list])
    if (e != kExtension) kept.push_back(e);
  if (kept.empty()) doc.erase(list);
  else doc[list] = kept;
}

bool isFallback(const json& buffer) {
  const json* ext = buffer.contains("extensions") ? &buffer["extensions"] : nullptr;
  return ext && ext->is_object() && ext->contains(kExtension) && (*ext)[kExtension].value("fallback", false);
}

uint64_t unsignedField(const json& o, const char* key, const std::string& at, std::optional<uint64_t> fallback = std::nullopt) {
  if (!o.contains(key)) {
    if (fallback) return *fallback;
    throw InputError(at, std::string("'") + key + "' is missing");
  }
  if (!o[key].is_number_unsigned()) throw InputError(at + "/" + key, "must be a non-negative integer");
  return o[key].get<uint64_t>();
}

// The bytes of buffer `index` as the file stores them: the GLB's binary chunk, a data: URI,
// or a file beside the model (through the resolver, like every other file).
class SourceBuffers {
 public:
  SourceBuffers(const json& buffers, const GlbChunks& glb, const std::string& name, const FileResolver& resolver)
      : buffers_(buffers), glb_(glb), name_(name), resolver_(resolver) {}

  const std::vector<uint8_t>& bytes(uint64_t index, const std::string& at) {
    if (index >= buffers_.size()) throw InputError(at + "/buffer", "buffer index " + std::to_string(index) + " out of range");
    if (auto it = loaded_.find(index); it != loaded_.end()) return it->second;
    const json& b = buffers_[index];
    const std::string where = name_ + ": /buffers/" + std::to_string(index);
    std::vector<uint8_t> data;
    const std::string uri = b.is_object() ? b.value("uri", std::string()) : std::string();
    if (uri.empty()) {
      if (index != 0 || !glb_.bin) throw InputError(where, "has no 'uri' and is not a GLB's binary chunk");
      data.assign(glb_.bin, glb_.bin + glb_.binSize);
    } else if (tinygltf::IsDataURI(uri)) {
      std::string mime;
      if (!tinygltf::DecodeDataURI(&data, mime, uri, 0, false)) throw InputError(where + "/uri", "is not a valid base64 data: URI");
    } else {
      checkRelativeUri(percentDecode(uri), where + "/uri");
      data = resolver_.read(percentDecode(uri));
    }
    return loaded_.emplace(index, std::move(data)).first->second;
  }

 private:
  const json& buffers_;
  const GlbChunks& glb_;
  const std::string& name_;
  const FileResolver& resolver_;
  std::map<uint64_t, std::vector<uint8_t>> loaded_;
};

// Decodes one compressed view (the extension's object `ext`, at pointer `at`) into `out`.
void decodeView(const json& ext, const std::string& at, SourceBuffers& sources, uint64_t byteLength, std::vector<uint8_t>& out) {
  const uint64_t offset = unsignedField(ext, "byteOffset", at, 0), length = unsignedField(ext, "byteLength", at);
  const uint64_t stride = unsignedField(ext, "byteStride", at), count = unsignedField(ext, "count", at);
  const std::vector<uint8_t>& source = sources.bytes(unsignedField(ext, "buffer", at), at);
  if (offset > source.size() || length > source.size() - offset)
    throw InputError(at, "byteOffset " + std::to_string(offset) + " + byteLength " + std::to_string(length) + " runs past its buffer (" +
                             std::to_string(source.size()) + " bytes)");
  const std::string mode = ext.value("mode", std::string());
  const std::string filter = ext.value("filter", std::string("NONE"));
  const bool attributes = mode == "ATTRIBUTES";
  if (!attributes && mode != "TRIANGLES" && mode != "INDICES") throw InputError(at + "/mode", "must be ATTRIBUTES, TRIANGLES or INDICES");
  if (attributes ? (stride == 0 || stride > 256 || stride % 4 != 0) : (stride != 2 && stride != 4))
    throw InputError(at + "/byteStride", attributes ? "must be a multiple of 4 from 4 to 256" : "must be 2 or 4 for indices");
  if (count > byteLength / stride) throw InputError(at + "/count", "count x byteStride exceeds the bufferView's byteLength");
  if (mode == "TRIANGLES" && count % 3 != 0) throw InputError(at + "/count", "TRIANGLES data must hold whole triangles");
  if (!attributes && filter != "NONE") throw InputError(at + "/filter", "only ATTRIBUTES data may be filtered");

  const size_t start = out.size();
  out.resize(start + ((byteLength + 15) & ~uint64_t(15)));  // views 16-byte aligned
  uint8_t* dst = out.data() + start;
  const uint8_t* src = source.data() + offset;
  const int result = attributes          ? meshopt_decodeVertexBuffer(dst, count, stride, src, length)
                     : mode == "TRIANGLES" ? meshopt_decodeIndexBuffer(dst, count, stride, src, length)
                                           : meshopt_decodeIndexSequence(dst, count, stride, src, length);
  if (result != 0) throw InputError(at, "the compressed " + mode + " data is corrupt (meshoptimizer's decoder refused it)");
  if (filter == "OCTAHEDRAL" && (stride == 4 || stride == 8)) meshopt_decodeFilterOct(dst, count, stride);
  else if (filter == "QUATERNION" && stride == 8) meshopt_decodeFilterQuat(dst, count, stride);
  else if (filter == "EXPONENTIAL") meshopt_decodeFilterExp(dst, count, stride);
  else if (filter != "NONE") throw InputError(at + "/filter", "filter '" + filter + "' does not apply to byteStride " + std::to_string(stride));
}

std::vector<uint8_t> assembleGlb(const std::string& jsonText, const std::vector<uint8_t>& bin) {
  auto padded = [](size_t n) { return (n + 3) & ~size_t(3); };
  const size_t jsonLength = padded(jsonText.size()), binLength = padded(bin.size());
  std::vector<uint8_t> glb;
  auto u32 = [&](uint64_t v) {
    const uint32_t x = static_cast<uint32_t>(v);
    glb.insert(glb.end(), reinterpret_cast<const uint8_t*>(&x), reinterpret_cast<const uint8_t*>(&x) + 4);
  };
  glb.insert(glb.end(), {'g', 'l', 'T', 'F'});
  u32(2);
  u32(12 + 8 + jsonLength + 8 + binLength);
  u32(jsonLength);
  u32(0x4E4F534A);  // JSON
  glb.insert(glb.end(), jsonText.begin(), jsonText.end());
  glb.resize(glb.size() + jsonLength - jsonText.size(), ' ');
  u32(binLength);
  u32(0x004E4942);  // BIN
  glb.insert(glb.end(), bin.begin(), bin.end());
  glb.resize(glb.size() + binLength - bin.size(), 0);
  return glb;
}

}  // namespace

std::optional<std::vector<uint8_t>> decodeMeshoptCompression(const std::vector<uint8_t>& bytes, bool binary, const std::string& name,
                                                             const FileResolver& resolver) {
  const GlbChunks glb = binary ? glbChunks(bytes) : GlbChunks{{reinterpret_cast<const char*>(bytes.data()), bytes.size()}, nullptr, 0};
  json doc = json::parse(glb.json, nullptr, false);
  if (!doc.is_object() || !usesExtension(doc)) return std::nullopt;
  json buffers = doc.value("buffers", json::array());
  if (!buffers.is_array()) throw InputError(name + ": /buffers", "must be an array");

  // The new binary chunk: the old one (buffer 0 of a GLB), then every decoded view.
  std::vector<uint8_t> bin;
  const bool keepsBin = binary && glb.bin && !buffers.empty() && buffers[0].is_object() && !buffers[0].contains("uri");
  if (keepsBin) bin.assign(glb.bin, glb.bin + ((glb.binSize + 15) & ~size_t(15)));
  std::vector<int64_t> newIndex(buffers.size(), -1);  // old buffer -> new; -1: dropped
  json kept = json::array({json{{"byteLength", 0}}});   // [0]: the binary chunk
  for (size_t i = 0; i < buffers.size(); ++i) {
    if (keepsBin && i == 0) newIndex[0] = 0;
    else if (!isFallback(buffers[i])) {
      newIndex[i] = static_cast<int64_t>(kept.size());
      kept.push_back(buffers[i]);
    }
  }

  SourceBuffers sources(buffers, glb, name, resolver);
  if (!doc.contains("bufferViews")) doc["bufferViews"] = json::array();
  json& views = doc["bufferViews"];
  if (!views.is_array()) throw InputError(name + ": /bufferViews", "must be an array");
  uint64_t decoded = 0;
  for (size_t v = 0; v < views.size(); ++v) {
    json& view = views[v];
    const std::string at = name + ": /bufferViews/" + std::to_string(v);
    if (!view.is_object()) throw InputError(at, "must be an object");
    if (view.contains("extensions") && view["extensions"].is_object() && view["extensions"].contains(kExtension)) {
      const std::string extAt = at + "/extensions/" + kExtension;
      const uint64_t byteLength = unsignedField(view, "byteLength", at);
      decoded += byteLength;
      if (decoded > kMaxMeshoptDecodedBytes)
        throw InputError(extAt, "decoded views exceed " + std::to_string(kMaxMeshoptDecodedBytes >> 20) + " MiB", InputErrorKind::TooLarge);
      const size_t offset = bin.size();
      decodeView(view["extensions"][kExtension], extAt, sources, byteLength, bin);
      view["extensions"].erase(kExtension);
      if (view["extensions"].empty()) view.erase("extensions");
      view["buffer"] = 0;
      view["byteOffset"] = offset;
    } else {
      const uint64_t buffer = unsignedField(view, "buffer", at);
      if (buffer >= buffers.size()) throw InputError(at + "/buffer", "buffer index " + std::to_string(buffer) + " out of range");
      if (newIndex[buffer] < 0) throw InputError(at + "/buffer", "names a fallback buffer, which holds no data, and is not compressed");
      view["buffer"] = newIndex[buffer];
    }
  }
  kept[0]["byteLength"] = std::max<size_t>(bin.size(), 4);
  if (bin.empty()) bin.resize(4);
  doc["buffers"] = kept;
  dropExtensionName(doc, "extensionsUsed");
  dropExtensionName(doc, "extensionsRequired");
  return assembleGlb(doc.dump(), bin);
}

}  // namespace lucent
