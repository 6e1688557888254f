#include "gltf/gltf_parse.h"

#include <algorithm>
#include <cctype>
#include <limits>
#include <set>
#include <span>

#include <nlohmann/json.hpp>

#include "core/bounded_json.h"
#include "core/error.h"
#include "gltf/accessor_reader.h"
#include "gltf/compressed_geometry.h"
#include "gltf/gltf_properties.h"

namespace lucent {
namespace {

// Extensions whose presence in extensionsRequired we can honour.
const std::set<std::string> kSupportedRequiredExtensions = {"KHR_texture_transform",      "KHR_materials_emissive_strength",
                                                            "KHR_lights_punctual",        "KHR_materials_volume",
                                                            "KHR_mesh_quantization",      "LUCENT_materials_translucency",
                                                            "EXT_meshopt_compression",    "KHR_draco_mesh_compression",
                                                            "KHR_materials_clearcoat",    "KHR_materials_iridescence",
                                                            "KHR_materials_unlit",        "KHR_materials_pbrSpecularGlossiness",
                                                            "KHR_materials_transmission", "EXT_mesh_gpu_instancing",
                                                            "KHR_materials_ior",          "KHR_materials_specular",
                                                            "KHR_materials_variants",     "KHR_materials_sheen",
                                                            "KHR_materials_anisotropy"};

// tinygltf's file and image callbacks: files read only through a FileResolver, so that no
// path is opened unchecked, and image bytes only through a checked buffer view.
struct ParseContext {
  const FileResolver* resolver;
  const tinygltf::Model* gltf;  // the model being parsed: its buffers and views come before its images
  std::string modelName;
  std::vector<Problem> problems;
};

bool resolverFileExists(const std::string&, void*) { return true; }
std::string resolverExpandPath(const std::string& path, void*) { return path; }
bool resolverReadWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  auto* ctx = static_cast<ParseContext*>(user);
  try {
    *out = ctx->resolver->read(path);  // tinygltf has percent-decoded it
    return true;
  } catch (const InputError& e) {
    for (const Problem& p : e.problems()) ctx->problems.push_back(p);
    if (err) *err += e.what();
    return false;
  }
}
bool refuseWrite(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err = "writing is not allowed";
  return false;
}

// Keeps image bytes encoded: a texture is decoded only if a drawn material uses it. An image in
// a buffer view is read through bufferViewBytes: tinygltf hands over the view's byteLength from
// its byteOffset without checking either against the buffer.
bool keepImageEncoded(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int, const unsigned char* bytes,
                      int size, void* user) {
  auto* ctx = static_cast<ParseContext*>(user);
  try {
    const std::span<const uint8_t> encoded =
        image->bufferView >= 0 ? bufferViewBytes(*ctx->gltf, image->bufferView, ctx->modelName, "/images/" + std::to_string(index))
                               : std::span<const uint8_t>(bytes, size_t(std::max(size, 0)));  // a file or data: URI tinygltf read itself
    image->image.assign(encoded.begin(), encoded.end());
    image->as_is = true;
    return true;
  } catch (const InputError& e) {
    for (const Problem& p : e.problems()) ctx->problems.push_back(p);
    if (err) *err += e.what();
    return false;
  }
}

// Refuses a model that requires an extension we do not decode, before tinygltf reads it
// (compressed buffers would otherwise fail with a misleading buffer-size error).
void checkRequiredExtensions(const nlohmann::json& doc, const std::string& name) {
  if (!doc.is_object() || !doc.contains("extensionsRequired") || !doc["extensionsRequired"].is_array()) return;
  for (const auto& ext : doc["extensionsRequired"])
    if (ext.is_string() && !kSupportedRequiredExtensions.count(ext.get<std::string>()))
      throw InputError(name + ": /extensionsRequired", "requires extension " + ext.get<std::string>() + ", which lucent does not decode");
}

}  // namespace

tinygltf::Model parseGltf(const std::vector<uint8_t>& input, const std::string& name, const FileResolver& resolver,
                          const ModelLimits& limits, const Cancellation& cancel) {
  if (input.size() > std::numeric_limits<unsigned int>::max())
    throw InputError(name, "model file is larger than 4 GiB", InputErrorKind::TooLarge);
  bool binary = isGlb(input);
  // Told apart before the JSON's nesting is scanned: random bytes are "not a glTF", not "nested too deep".
  const auto firstByte = std::find_if(input.begin(), input.end(), [](uint8_t c) { return !std::isspace(c); });
  if (!binary && (firstByte == input.end() || *firstByte != '{'))
    throw InputError(name, "not a glTF: neither a GLB (which starts with 'glTF') nor glTF JSON (which starts with '{')");
  const GlbChunks chunks = binary ? checkedGlbChunks(input, name) : GlbChunks{{reinterpret_cast<const char*>(input.data()), input.size()}};
  if (chunks.json.size() > limits.maxJsonBytes)
    throw InputError(name,
                     "the glTF JSON is " + std::to_string(chunks.json.size()) + " bytes; at most " + std::to_string(limits.maxJsonBytes) +
                         " are allowed",
                     InputErrorKind::TooLarge);
  const nlohmann::json doc = parseBoundedJson(chunks.json, limits.maxJsonDepth, name);
  checkRequiredExtensions(doc, name);
  checkGltfProperties(doc, name, cancel);
  const std::optional<std::vector<uint8_t>> decoded = decodeCompressedGeometry(doc, chunks, name, resolver, limits.maxDecodedBytes, cancel);
  const std::vector<uint8_t>& bytes = decoded ? *decoded : input;
  if (bytes.size() > std::numeric_limits<unsigned int>::max())
    throw InputError(name, "model is larger than 4 GiB once its compressed geometry is decoded", InputErrorKind::TooLarge);
  binary = binary || decoded;

  tinygltf::Model gltf;
  ParseContext ctx{&resolver, &gltf, name, {}};
  tinygltf::TinyGLTF parser;
  parser.SetFsCallbacks({&resolverFileExists, &resolverExpandPath, &resolverReadWholeFile, &refuseWrite, &ctx});
  parser.SetImageLoader(&keepImageEncoded, &ctx);
  std::string err, warn;
  const bool ok = binary ? parser.LoadBinaryFromMemory(&gltf, &err, &warn, bytes.data(), static_cast<unsigned>(bytes.size()), "")
                         : parser.LoadASCIIFromString(&gltf, &err, &warn, reinterpret_cast<const char*>(bytes.data()),
                                                      static_cast<unsigned>(bytes.size()), "");
  if (!ctx.problems.empty()) throw InputError(ctx.problems);
  if (!ok) {
    while (!err.empty() && (err.back() == '\n' || err.back() == ' ')) err.pop_back();
    throw InputError(name, "not a valid glTF 2.0 file: " + (err.empty() ? std::string("unknown parse error") : err));
  }
  return gltf;
}

}  // namespace lucent
