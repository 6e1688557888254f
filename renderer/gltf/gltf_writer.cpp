#include "gltf/gltf_writer.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <set>
#include <sstream>

#include "core/file_resolver.h"
#include "gltf/gltf_parse.h"
#include "image/image_output.h"

namespace lucent {
namespace {

constexpr const char* kExtension = "LUCENT_materials_translucency";
constexpr int kArrayBuffer = 34962;

class GlbBuilder {
 public:
  explicit GlbBuilder(tinygltf::Model& g) : g_(g) { mergeBuffers(); }

  // Appends bytes to the single binary buffer as a new bufferView; returns its index.
  int addView(const void* data, size_t bytes, int target = 0) {
    std::vector<unsigned char>& bin = g_.buffers[0].data;
    while (bin.size() % 4) bin.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = bin.size();
    view.byteLength = bytes;
    view.target = target;
    const auto* p = static_cast<const unsigned char*>(data);
    bin.insert(bin.end(), p, p + bytes);
    g_.bufferViews.push_back(view);
    return static_cast<int>(g_.bufferViews.size()) - 1;
  }

  // Images named by URI (files beside a .gltf, data: URIs) move into the binary buffer.
  void embedImages() {
    for (tinygltf::Image& image : g_.images) {
      if (image.bufferView >= 0 || image.image.empty()) continue;
      image.mimeType = image.image.size() > 3 && image.image[0] == 0x89 && image.image[1] == 'P' ? "image/png" : "image/jpeg";
      image.bufferView = addView(image.image.data(), image.image.size());
      image.uri.clear();
    }
  }

  int addTexture(const std::string& name, const std::vector<uint8_t>& png) {
    tinygltf::Image image;
    image.name = name;
    image.mimeType = "image/png";
    image.bufferView = addView(png.data(), png.size());
    g_.images.push_back(image);
    tinygltf::Sampler sampler;
    sampler.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
    sampler.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR;
    g_.samplers.push_back(sampler);
    tinygltf::Texture texture;
    texture.source = static_cast<int>(g_.images.size()) - 1;
    texture.sampler = static_cast<int>(g_.samplers.size()) - 1;
    g_.textures.push_back(texture);
    return static_cast<int>(g_.textures.size()) - 1;
  }

  // `components` floats an element (1: SCALAR, 3: VEC3), interleaved.
  int addFloatAccessor(const std::vector<float>& values, int components) {
    tinygltf::Accessor a;
    a.bufferView = addView(values.data(), values.size() * sizeof(float), kArrayBuffer);
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.type = components == 3 ? TINYGLTF_TYPE_VEC3 : TINYGLTF_TYPE_SCALAR;
    a.count = values.size() / components;
    g_.accessors.push_back(a);
    return static_cast<int>(g_.accessors.size()) - 1;
  }

 private:
  // One buffer, stored in the GLB's BIN chunk: every bufferView is moved onto it.
  void mergeBuffers() {
    tinygltf::Buffer merged;
    std::vector<size_t> offset;
    for (const tinygltf::Buffer& b : g_.buffers) {
      while (merged.data.size() % 8) merged.data.push_back(0);
      offset.push_back(merged.data.size());
      merged.data.insert(merged.data.end(), b.data.begin(), b.data.end());
    }
    for (tinygltf::BufferView& v : g_.bufferViews) {
      v.byteOffset += offset.at(v.buffer);
      v.buffer = 0;
    }
    g_.buffers = {merged};
  }

  tinygltf::Model& g_;
};

// The material's LUCENT_materials_translucency object, created if absent.
tinygltf::Value::Object& translucencyOf(tinygltf::Material& m) {
  tinygltf::Value& ext = m.extensions[kExtension];
  if (!ext.IsObject()) ext = tinygltf::Value(tinygltf::Value::Object{});
  return ext.Get<tinygltf::Value::Object>();
}

tinygltf::Value textureInfo(int index) {
  return tinygltf::Value(tinygltf::Value::Object{{"index", tinygltf::Value(index)}, {"texCoord", tinygltf::Value(0)}});
}

void attachVertexValues(tinygltf::Model& g, GlbBuilder& glb, const Model& model, const ThicknessAttachment& a, Warnings& warnings) {
  std::set<std::pair<int, int>> done;  // (mesh, primitive): a mesh instanced twice keeps its first instance
  bool instanced = false;
  for (const Primitive& p : model.primitives) {
    if (p.material != a.material || p.gltfMesh < 0) continue;
    instanced = instanced || p.instanceCount > 1;
    if (!done.insert({p.gltfMesh, p.gltfPrimitive}).second) {
      instanced = true;
      continue;
    }
    tinygltf::Primitive& prim = g.meshes[p.gltfMesh].primitives[p.gltfPrimitive];
    // A scalar of the occlusion law, a VEC3 of the transmittance law's three channels.
    const size_t channels = static_cast<size_t>(a.channels), vertices = a.vertexValues.size() / channels;
    std::vector<float> values(g.accessors[prim.attributes.at("POSITION")].count * channels, 0.0f);
    for (uint32_t i = p.firstIndex; i < p.firstIndex + p.indexCount; ++i) {
      const uint32_t v = model.indices[i];
      for (size_t c = 0; c < channels; ++c) values[model.vertexSource[v] * channels + c] = a.vertexValues[c * vertices + v];
    }
    prim.attributes["_THICKNESS"] = glb.addFloatAccessor(values, a.channels);
  }
  if (instanced)
    warnings.add("material '" + model.materials[a.material].name +
                 "': a mesh drawn by several nodes keeps the _THICKNESS of its first instance");
}

}  // namespace

std::vector<uint8_t> glbWithThickness(const std::vector<uint8_t>& input, const std::string& name, const FileResolver& files,
                                      const Model& model, const std::vector<ThicknessAttachment>& attachments, Warnings& warnings) {
  tinygltf::Model g = parseGltf(input, name, files);
  if (g.buffers.empty()) g.buffers.emplace_back();
  GlbBuilder glb(g);
  glb.embedImages();
  for (const ThicknessAttachment& a : attachments) {
    if (a.material >= static_cast<int>(g.materials.size())) {
      warnings.add("primitives without a material have no material to carry their baked thickness; left out");
      continue;
    }
    tinygltf::Material& m = g.materials[a.material];
    tinygltf::Value::Object& ext = translucencyOf(m);
    if (!a.map.empty()) {
      const int texture = glb.addTexture("thickness of " + m.name, encodeMap(a.map, a.resolution, ImageFormat::Png, 16, a.channels));
      ext["thicknessTexture"] = textureInfo(texture);
    } else {
      ext.erase("thicknessTexture");
      attachVertexValues(g, glb, model, a, warnings);
    }
  }
  if (std::find(g.extensionsUsed.begin(), g.extensionsUsed.end(), kExtension) == g.extensionsUsed.end())
    g.extensionsUsed.push_back(kExtension);
  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&g, out, false, true)) throw std::runtime_error("could not serialise the GLB");
  const std::string bytes = out.str();
  return std::vector<uint8_t>(bytes.begin(), bytes.end());
}

}  // namespace lucent
