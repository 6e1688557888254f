#include "gltf/gltf_rewrite.h"

#include <algorithm>

#include <tiny_gltf.h>

#include "core/checked_math.h"
#include "core/file_resolver.h"
#include "gltf/glb_container.h"

namespace lucent {
namespace {

using nlohmann::json;

constexpr int64_t kNoBuffer = -1;  // a view's buffer while it points at a dropped fallback

bool isFallbackBuffer(const json& buffer) {
  if (!buffer.is_object() || !buffer.contains("extensions") || !buffer["extensions"].is_object()) return false;
  const json& ext = buffer["extensions"];
  if (!ext.contains("EXT_meshopt_compression") || !ext["EXT_meshopt_compression"].is_object()) return false;
  const json& fallback = ext["EXT_meshopt_compression"].value("fallback", json(false));
  return fallback.is_boolean() && fallback.get<bool>();
}

void dropExtensionName(json& doc, const char* list, const std::vector<std::string>& names) {
  if (!doc.contains(list) || !doc[list].is_array()) return;
  json kept = json::array();
  for (const json& e : doc[list])
    if (!e.is_string() || std::find(names.begin(), names.end(), e.get<std::string>()) == names.end()) kept.push_back(e);
  if (kept.empty())
    doc.erase(list);
  else
    doc[list] = kept;
}

size_t aligned(size_t n, size_t to) { return (n + to - 1) / to * to; }

}  // namespace

bool usesExtension(const json& doc, const std::string& extension) {
  if (!doc.contains("extensionsUsed") || !doc["extensionsUsed"].is_array()) return false;
  for (const json& e : doc["extensionsUsed"])
    if (e == extension) return true;
  return false;
}

const uint8_t* byteRange(const std::vector<uint8_t>& data, uint64_t offset, uint64_t length, const std::string& at) {
  if (!insideRange(offset, length, data.size()))
    throw InputError(at, "byteOffset " + std::to_string(offset) + " + byteLength " + std::to_string(length) + " runs past its buffer (" +
                             std::to_string(data.size()) + " bytes)");
  return data.data() + offset;
}

uint64_t unsignedField(const json& o, const char* key, const std::string& at, std::optional<uint64_t> fallback) {
  if (!o.is_object() || !o.contains(key)) {
    if (fallback) return *fallback;
    throw InputError(at, std::string("'") + key + "' is missing");
  }
  if (!o[key].is_number_unsigned()) throw InputError(at + "/" + key, "must be a non-negative integer");
  return o[key].get<uint64_t>();
}

std::string stringField(const json& o, const char* key, const std::string& at, std::optional<std::string> fallback) {
  if (!o.is_object() || !o.contains(key)) {
    if (fallback) return *fallback;
    throw InputError(at, std::string("'") + key + "' is missing");
  }
  if (!o[key].is_string()) throw InputError(at + "/" + key, "must be a string");
  return o[key].get<std::string>();
}

GltfRewrite::GltfRewrite(json doc, const GlbChunks& glb, const std::string& name, const FileResolver& resolver, uint64_t maxDecodedBytes,
                         const Cancellation& cancel)
    : doc_(std::move(doc)), glb_(glb), name_(name), resolver_(resolver), maxDecodedBytes_(maxDecodedBytes), cancel_(cancel) {
  inputBuffers_ = doc_.value("buffers", json::array());
  if (!inputBuffers_.is_array()) throw InputError(name + ": /buffers", "must be an array");
  keepsBin_ = glb.bin && !inputBuffers_.empty() && inputBuffers_[0].is_object() && !inputBuffers_[0].contains("uri");
  if (keepsBin_) bin_.assign(glb.bin, glb.bin + glb.binSize);
  bin_.resize(aligned(bin_.size(), 16));
  inputIndex_ = {0};
  for (uint64_t i = 0; i < inputBuffers_.size(); ++i) {
    if (keepsBin_ && i == 0) {
      newIndex_.push_back(0);
    } else if (isFallbackBuffer(inputBuffers_[i])) {
      newIndex_.push_back(kNoBuffer);
    } else {
      newIndex_.push_back(static_cast<int64_t>(inputIndex_.size()));
      inputIndex_.push_back(i);
    }
  }
  if (!doc_.contains("bufferViews")) doc_["bufferViews"] = json::array();
  json& views = doc_["bufferViews"];
  if (!views.is_array()) throw InputError(name + ": /bufferViews", "must be an array");
  for (size_t v = 0; v < views.size(); ++v) {
    const std::string at = name + ": /bufferViews/" + std::to_string(v);
    const uint64_t buffer = unsignedField(views[v], "buffer", at);
    if (buffer >= newIndex_.size()) throw InputError(at + "/buffer", "buffer index " + std::to_string(buffer) + " out of range");
    views[v]["buffer"] = newIndex_[buffer];
  }
}

const std::vector<uint8_t>& GltfRewrite::inputBuffer(uint64_t index, const std::string& at) {
  if (index >= inputBuffers_.size()) throw InputError(at + "/buffer", "buffer index " + std::to_string(index) + " out of range");
  if (auto it = loaded_.find(index); it != loaded_.end()) return it->second;
  const json& b = inputBuffers_[index];
  const std::string where = name_ + ": /buffers/" + std::to_string(index);
  std::vector<uint8_t> data;
  const std::string uri = stringField(b, "uri", where, "");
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

std::vector<uint8_t> GltfRewrite::viewBytes(uint64_t index, const std::string& at) {
  const json& views = doc_["bufferViews"];
  if (index >= views.size()) throw InputError(at + "/bufferView", "bufferView index " + std::to_string(index) + " out of range");
  const json& view = views[index];
  const std::string viewAt = name_ + ": /bufferViews/" + std::to_string(index);
  const int64_t buffer = view["buffer"].get<int64_t>();
  if (buffer == kNoBuffer) throw InputError(viewAt + "/buffer", "names a fallback buffer, which holds no data");
  // Buffer 0 is the binary chunk being built: the input's own first, then decoded views.
  const std::vector<uint8_t>& data = buffer == 0 ? bin_ : inputBuffer(inputIndex_[buffer], viewAt);
  const uint64_t offset = unsignedField(view, "byteOffset", viewAt, 0), length = unsignedField(view, "byteLength", viewAt);
  const uint8_t* start = byteRange(data, offset, length, viewAt);
  return {start, start + length};
}

size_t GltfRewrite::appendToBinary(uint64_t bytes, const std::string& at) {
  cancel_.check();
  const std::optional<uint64_t> total = checkedAdd(decoded_, bytes);
  if (!total || *total > maxDecodedBytes_)
    throw InputError(at, "decoded geometry exceeds the limit of " + std::to_string(maxDecodedBytes_) + " bytes", InputErrorKind::TooLarge);
  decoded_ = *total;
  const size_t offset = bin_.size();
  bin_.resize(offset + aligned(bytes, 16));
  return offset;
}

uint64_t GltfRewrite::appendView(uint64_t bytes, const std::string& at) {
  const size_t offset = appendToBinary(bytes, at);
  json& views = doc_["bufferViews"];
  views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", std::max<uint64_t>(bytes, 1)}});
  return views.size() - 1;
}

std::vector<uint8_t> GltfRewrite::finish(const std::vector<std::string>& decodedExtensions) {
  const json& views = doc_["bufferViews"];
  for (size_t v = 0; v < views.size(); ++v)
    if (views[v]["buffer"] == kNoBuffer)
      throw InputError(name_ + ": /bufferViews/" + std::to_string(v) + "/buffer",
                       "names a fallback buffer, which holds no data, and is not compressed");
  if (bin_.empty()) bin_.resize(4);
  json buffers = json::array({{{"byteLength", bin_.size()}}});
  for (size_t n = 1; n < inputIndex_.size(); ++n) buffers.push_back(inputBuffers_[inputIndex_[n]]);
  doc_["buffers"] = buffers;
  dropExtensionName(doc_, "extensionsUsed", decodedExtensions);
  dropExtensionName(doc_, "extensionsRequired", decodedExtensions);
  return assembleGlb(doc_.dump(), bin_);
}

}  // namespace lucent
