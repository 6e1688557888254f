#include "pipeline/thickness_bakes.h"

#include <cstdio>
#include <limits>
#include <map>
#include <set>

#include "core/elapsed.h"
#include "core/error.h"
#include "core/invariant.h"
#include "core/recently_used.h"
#include "image/image_output.h"

namespace lucent {
namespace {

constexpr size_t kKeptModels = 4;

template <typename List>
void trim(List& list) {
  while (list.size() > kKeptModels) list.pop_back();
}

// The baked map as a texture of the model copy: 8-bit linear PNG, repeat, trilinear.
TextureRef attachTexture(Model& model, const MaterialBake& b) {
  ModelImage image;
  image.name = "baked thickness of material '" + b.name + "'";
  image.encoded = encodeMap(b.result.map, b.result.resolution, ImageFormat::Png, 8, b.result.channels);
  model.images.push_back(std::move(image));
  model.textures.push_back({static_cast<int>(model.images.size()) - 1, SamplerState{}});
  return TextureRef{static_cast<int>(model.textures.size()) - 1, 0};
}

// Vertex v's t: grey, or its three channels.
glm::vec3 vertexThickness(const bake::BakeResult& r, uint32_t v) {
  const size_t vertices = r.vertexValues.size() / r.channels;
  // By the loaded model's vertices (modelVertexValues); the copy it is attached to may have more.
  LUCENT_CHECK(v < vertices, "a vertex bake holds a value a channel for each vertex it is read at");
  if (r.channels == 1) return glm::vec3(r.vertexValues[v]);
  return {r.vertexValues[v], r.vertexValues[vertices + v], r.vertexValues[2 * vertices + v]};
}

}  // namespace

BakeGeometry bakeGeometryOf(const Model& model) {
  BakeGeometry g;
  bake::Mesh& mesh = g.mesh;
  mesh.positions.reserve(model.vertices.size());
  mesh.normals.reserve(model.vertices.size());
  mesh.uvs.reserve(model.vertices.size());
  for (const Vertex& v : model.vertices) {
    mesh.positions.push_back(v.position);
    mesh.normals.push_back(v.normal);
    mesh.uvs.push_back(v.uv0);
  }
  // By vertex: the instance the first placement to use it moved it to (none yet: UINT32_MAX),
  // and its copy at the placement being built, made on the placement's first use (`mark`).
  std::vector<uint32_t> placedAt(model.vertices.size(), UINT32_MAX), copied(model.vertices.size()), mark(model.vertices.size(), UINT32_MAX);
  uint32_t pass = 0;
  for (const Primitive& p : model.primitives) {
    g.firstPlaced.push_back(static_cast<uint32_t>(mesh.indices.size()));
    for (uint32_t k = p.firstInstance; k < p.firstInstance + p.instanceCount; ++k, ++pass) {
      if (mesh.positions.size() + 3ull * p.indexCount > UINT32_MAX || mesh.indices.size() + p.indexCount > UINT32_MAX)
        throw InputError("the model", "its placed triangles are too many to bake: 2^32 vertices or indices", InputErrorKind::TooLarge);
      const Instance& instance = model.instances[k];
      for (uint32_t i = p.firstIndex; i < p.firstIndex + p.indexCount; ++i) {
        const uint32_t v = model.indices[i];
        if (mark[v] != pass) {
          mark[v] = pass;
          if (placedAt[v] == UINT32_MAX) placedAt[v] = k;
          copied[v] = placedAt[v] == k ? v : static_cast<uint32_t>(mesh.positions.size());
          if (copied[v] != v) {
            mesh.positions.emplace_back();
            mesh.normals.emplace_back();
            mesh.uvs.push_back(model.vertices[v].uv0);
          }
          if (k != 0) {  // Model::instances[0] is the identity: a vertex there stays as loaded
            mesh.positions[copied[v]] = glm::vec3(instance.world * glm::vec4(model.vertices[v].position, 1.0f));
            mesh.normals[copied[v]] = instance.normalMatrix * model.vertices[v].normal;
          }
        }
        mesh.indices.push_back(copied[v]);
      }
      mesh.primitives.push_back({static_cast<uint32_t>(mesh.indices.size()) - p.indexCount, p.indexCount, p.material, p.hasUv0});
    }
  }
  return g;
}

std::vector<float> modelVertexValues(const Model& model, const BakeGeometry& geometry, const bake::BakeResult& result, int material) {
  const size_t channels = static_cast<size_t>(result.channels), baked = geometry.mesh.positions.size(), kept = model.vertices.size();
  std::vector<float> values(kept * channels, 0.0f);
  std::vector<bool> written(kept, false);  // by vertex: the first placement of the material's first primitive using it wins
  for (size_t k = 0; k < model.primitives.size(); ++k) {
    const Primitive& p = model.primitives[k];
    if (p.material != material || !p.instanceCount) continue;
    for (uint32_t i = 0; i < p.indexCount; ++i) {
      const uint32_t v = model.indices[p.firstIndex + i], at = geometry.mesh.indices[geometry.firstPlaced[k] + i];
      if (written[v]) continue;
      written[v] = true;
      for (size_t c = 0; c < channels; ++c) values[c * kept + v] = result.vertexValues[c * baked + at];
    }
  }
  return values;
}

void attachVertexValues(Model& model, const MaterialBake& b) {
  LUCENT_CHECK(b.result.vertexValues.size() % b.result.channels == 0, "a vertex bake holds every channel of each vertex");
  std::set<uint32_t> others;  // the first vertices of the geometries other materials draw
  for (const Primitive& p : model.primitives)
    if (p.material != b.material) others.insert(p.firstVertex);
  std::map<uint32_t, uint32_t> copyOf;  // a shared geometry's first vertex -> its copy's
  for (Primitive& p : model.primitives) {
    if (p.material != b.material) continue;
    p.hasThickness = true;
    const uint32_t valuesFrom = p.firstIndex;  // the indices the values follow
    if (others.count(p.firstVertex)) {
      const auto [it, fresh] = copyOf.try_emplace(p.firstVertex, static_cast<uint32_t>(model.vertices.size()));
      for (uint32_t v = 0; fresh && v < p.vertexCount; ++v) {
        model.vertices.push_back(model.vertices[p.firstVertex + v]);
        model.vertexSource.push_back(model.vertexSource[p.firstVertex + v]);
      }
      p.firstIndex = static_cast<uint32_t>(model.indices.size());
      for (uint32_t i = 0; i < p.indexCount; ++i) model.indices.push_back(model.indices[valuesFrom + i] - p.firstVertex + it->second);
      p.firstVertex = it->second;
    }
    for (uint32_t i = 0; i < p.indexCount; ++i)
      model.vertices[model.indices[p.firstIndex + i]].thickness = vertexThickness(b.result, model.indices[valuesFrom + i]);
  }
}

std::vector<int> materialsToBake(const Model& model, const std::vector<std::string>& names, const std::string& modelName,
                                 const std::string& namesWhere) {
  const std::vector<bool> drawn = model.materialsWithTriangles();
  std::vector<int> out;
  if (names.empty()) {
    for (size_t i = 0; i < drawn.size(); ++i)
      if (drawn[i]) out.push_back(static_cast<int>(i));
    if (out.empty()) throw InputError(modelName, "the model has no triangles: nothing to bake");
    return out;
  }
  for (const std::string& name : names) {
    size_t i = 0;
    while (i < model.materials.size() && model.materials[i].name != name) ++i;
    if (i == model.materials.size()) throw InputError(namesWhere, "the model has no material named '" + name + "'");
    if (!drawn[i]) throw InputError(namesWhere, "material '" + name + "' draws no triangles: nothing to bake");
    out.push_back(static_cast<int>(i));
  }
  return out;
}

ThicknessBakes::Geometry& ThicknessBakes::geometry(const std::shared_ptr<const Model>& model) {
  if (auto* g = findAndRaise(geometries_, [&](const Geometry& g) { return g.model == model; })) return *g;
  Geometry g;
  g.model = model;
  g.baked = bakeGeometryOf(*model);
  g.hash = bake::geometryHash(g.baked.mesh);
  geometries_.push_front(std::move(g));
  trim(geometries_);
  return geometries_.front();
}

MaterialBake ThicknessBakes::bakeMaterial(const std::shared_ptr<const Model>& model, int material, const bake::Settings& settings,
                                          const std::function<void(double)>& progress) {
  std::lock_guard lock(mutex_);
  return bakeLocked(model, material, settings, progress);
}

std::optional<bake::BakeResult> ThicknessBakes::cached(const std::string& key, const Geometry& g, const bake::Settings& s) {
  std::optional<bake::BakeResult> hit = cache_ ? cache_->load(key) : std::nullopt;
  const bool onDisk = hit.has_value();
  if (!hit && shared_) hit = shared_->load(key, bake::maxEntryBytes(s, g.baked.mesh.positions.size()));
  if (hit && !bake::entryFits(*hit, g.baked.mesh, s)) {
    if (!saidUnfitEntry_)
      std::fprintf(stderr,
                   "lucent: the bake cache's entry %s does not fit the model it is keyed for (%zu values, %zu vertices); rebaking\n",
                   key.c_str(), hit->vertexValues.size(), g.baked.mesh.positions.size());
    saidUnfitEntry_ = true;
    return std::nullopt;
  }
  if (hit && !onDisk && cache_) cache_->store(key, *hit);  // another host baked it
  return hit;
}

MaterialBake ThicknessBakes::bakeLocked(const std::shared_ptr<const Model>& model, int material, const bake::Settings& settings,
                                        const std::function<void(double)>& progress) {
  Geometry& g = geometry(model);
  bake::Settings s = settings;
  s.maxRays = maxRays_;
  MaterialBake b;
  b.material = material;
  b.name = model->materials[material].name;
  const std::string key = bake::cacheKey(g.hash, material, s);
  std::optional<bake::BakeResult> hit = cached(key, g, s);
  b.cacheHit = hit.has_value();
  if (hit) {
    b.result = std::move(*hit);
  } else {
    if (!g.occluders) g.occluders = std::make_unique<bake::OccluderScene>(g.baked.mesh);
    b.result = bake::bakeMaterial(g.baked.mesh, *g.occluders, material, s, progress);
    if (cache_) cache_->store(key, b.result);
    if (shared_) shared_->store(key, b.result);
  }
  // Stored by the bake mesh's vertices; used by the model's.
  if (b.result.mode != bake::Mode::Texture) b.result.vertexValues = modelVertexValues(*model, g.baked, b.result, material);
  return b;
}

ThicknessBakes::Derived ThicknessBakes::makeDerived(const std::shared_ptr<const Model>& model, const std::string& keys,
                                                    const std::vector<MaterialBake>& bakes) {
  auto copy = std::make_shared<Model>(*model);
  Derived d{model, nullptr, keys, {}};
  for (const MaterialBake& b : bakes) {
    if (b.result.mode == bake::Mode::Texture)
      d.textureOf[b.material] = attachTexture(*copy, b);
    else
      attachVertexValues(*copy, b);
  }
  d.model = std::move(copy);
  return d;
}

BakedScene ThicknessBakes::apply(const std::shared_ptr<const Model>& model, ResolvedScene scene, const Cancellation& cancel,
                                 const Progress& progress) {
  const auto start = std::chrono::steady_clock::now();
  BakedScene out;
  out.model = model;
  const std::vector<bool> drawn = model->materialsWithTriangles();
  std::vector<int> needed;
  for (size_t i = 0; i < scene.materials.size(); ++i) {
    auto& t = scene.materials[i].translucency;
    if (!t || t->thickness != ThicknessKind::Bake) continue;
    if (drawn[i])
      needed.push_back(static_cast<int>(i));
    else
      t.reset();  // only points and lines draw it, if anything: they have no surface to bake, and are drawn opaque
  }
  out.needed = needed.size();
  if (needed.empty()) {
    out.scene = std::move(scene);
    return out;
  }

  std::lock_guard lock(mutex_);
  const std::string& hash = geometry(model).hash;
  std::string keys;
  for (int i : needed) keys += bake::cacheKey(hash, i, scene.materials[i].translucency->bake) + ";";
  Derived* d = findAndRaise(derived_, [&](const Derived& d) { return d.source == model && d.keys == keys; });
  out.reused = d != nullptr;
  if (!d) {
    for (int i : needed) {
      const ResolvedTranslucency& t = *scene.materials[i].translucency;
      const std::string label = "'" + model->materials[i].name + "'";
      try {
        out.bakes.push_back(bakeLocked(model, i, t.bake, [&](double fraction) {
          cancel.check();
          if (progress) progress(label, fraction);
        }));
      } catch (const bake::BakeError& e) {
        throw InputError(t.pointer.empty() ? "/materials" : t.pointer + "/bake/" + e.field,
                         "cannot bake material '" + model->materials[i].name + "': " + e.what(),
                         e.overBudget ? InputErrorKind::TooLarge : InputErrorKind::Unrenderable);
      }
    }
    derived_.push_front(makeDerived(model, keys, out.bakes));
    trim(derived_);
    d = &derived_.front();
  }
  for (int i : needed) {
    ResolvedTranslucency& t = *scene.materials[i].translucency;
    const auto texture = d->textureOf.find(i);
    t.thickness = texture != d->textureOf.end() ? ThicknessKind::Texture : ThicknessKind::Vertex;
    if (texture != d->textureOf.end()) t.texture = texture->second;
    t.sceneTextureUri.clear();
  }
  out.model = d->model;
  out.scene = std::move(scene);
  out.ms = msSince(start);
  return out;
}

}  // namespace lucent
