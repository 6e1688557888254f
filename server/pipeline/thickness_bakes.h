#pragma once
// ThicknessBakes: the step between a ResolvedScene and the renderer (architecture.md's
// "thickness" arrow). Every drawn translucent material whose thickness is a bake gets its
// map or vertex values from the bake cache, or from the baker on a miss, and nothing else
// is baked: a scene with no such material returns its model untouched. The results are
// attached to a copy of the model (an extra texture, or _THICKNESS values), which is kept
// in memory so that the renderer's GPU scene for it is reused by the next render.
#include <chrono>
#include <functional>
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "bake_cache.h"
#include "bake_mesh.h"
#include "core/cancellation.h"
#include "model/model.h"
#include "pipeline/redis_bake_store.h"
#include "scene/resolved_scene.h"

namespace lucent {

// The bake mesh of a model: its triangles in world space, each primitive at each of its
// instances, with their normals and TEXCOORD_0. Model::vertices come first, each placed by
// the first primitive that draws it, at its first instance (unmoved where that is the
// identity, as for every primitive placed once); the other placements' copies of the vertices
// their triangles use follow (at most three a placed triangle: within the triangle limit).
struct BakeGeometry {
  bake::Mesh mesh;
  std::vector<uint32_t> firstPlaced;  // by Model::primitives: where its first placement's indices start in mesh.indices
};
BakeGeometry bakeGeometryOf(const Model& model);

// A vertex-mode bake of `material` (values by bake mesh vertex) as Model::vertices hold it: a
// geometry drawn several times takes the values of the first placement of a primitive of the
// material, as a mesh written back to glTF does (gltf_writer.h).
std::vector<float> modelVertexValues(const Model& model, const BakeGeometry& geometry, const bake::BakeResult& result, int material);

struct MaterialBake {
  int material = 0;
  std::string name;
  bake::BakeResult result;
  bool cacheHit = false;
};

// A vertex-mode bake's values (by Model::vertices, modelVertexValues) as the material's
// vertices' thickness. Where the material's geometry is shared with another material's
// (meshes that name the same accessors), its primitives first get a copy of its vertices and
// their indices, once a geometry, so that the values stay the material's.
void attachVertexValues(Model& model, const MaterialBake& bake);

// The materials to bake: those named, or every one that draws a triangle. `namesWhere` is where
// the names were given, for errors ("--material" on the command line, "?material" over HTTP).
std::vector<int> materialsToBake(const Model& model, const std::vector<std::string>& names, const std::string& modelName,
                                 const std::string& namesWhere);

struct BakedScene {
  std::shared_ptr<const Model> model;  // the input, or a copy carrying the baked thickness
  ResolvedScene scene;                 // every Bake thickness replaced by Texture or Vertex
  std::vector<MaterialBake> bakes;     // the bakes run or read from the disk cache
  size_t needed = 0;                   // materials that needed a bake (0: nothing was done)
  bool reused = false;                 // the model copy of an earlier render carried them all
  double ms = 0;                       // the bakes' (ThicknessBakes::apply)
  double resolveMs = 0;                // the scene's resolution before them (bakeScene)
};

class ThicknessBakes {
 public:
  // `cache` may be null (nothing persists between processes). `maxRays` bounds every bake
  // (0: no limit).
  explicit ThicknessBakes(std::shared_ptr<bake::BakeCache> cache, uint64_t maxRays = bake::kDefaultMaxRays)
      : cache_(std::move(cache)), maxRays_(maxRays) {}

  // Throws Cancelled from inside a bake when `cancel` fires (checked after every batch of rays).
  // `progress` (may be empty) hears each bake that casts rays: its material ("'skin'") and the
  // fraction done, from the baker's worker threads.
  using Progress = std::function<void(const std::string& material, double fraction)>;
  BakedScene apply(const std::shared_ptr<const Model>& model, ResolvedScene scene, const Cancellation& cancel = Cancellation::none(),
                   const Progress& progress = {});

  uint64_t diskCacheBytes() const { return cache_ ? cache_->bytes() : 0; }

  // A cache shared with other processes and hosts, asked after the disk cache misses and given
  // every new bake (redis_bake_store.h).
  void shareThrough(std::shared_ptr<RedisBakeStore> shared) { shared_ = std::move(shared); }

  // One material's bake through the cache (the `lucent bake` command uses it directly);
  // `progress` may throw to stop the bake (the service's throws Cancelled).
  MaterialBake bakeMaterial(const std::shared_ptr<const Model>& model, int material, const bake::Settings& settings,
                            const std::function<void(double)>& progress = {});

 private:
  struct Geometry {  // what a model's bakes share: its mesh, hash and Embree scene
    std::shared_ptr<const Model> model;
    BakeGeometry baked;
    std::string hash;
    std::unique_ptr<bake::OccluderScene> occluders;  // built on the first cache miss
  };
  struct Derived {  // a model copy carrying bakes
    std::shared_ptr<const Model> source, model;
    std::string keys;
    std::map<int, TextureRef> textureOf;  // texture-mode materials; the others use _THICKNESS
  };
  Geometry& geometry(const std::shared_ptr<const Model>& model);
  // The entry for `key` from the disk cache, else the shared one (copied to disk), if it fits
  // the geometry; one that does not is a miss, logged once.
  std::optional<bake::BakeResult> cached(const std::string& key, const Geometry& g, const bake::Settings& settings);
  MaterialBake bakeLocked(const std::shared_ptr<const Model>& model, int material, const bake::Settings& settings,
                          const std::function<void(double)>& progress);
  Derived makeDerived(const std::shared_ptr<const Model>& model, const std::string& keys, const std::vector<MaterialBake>& bakes);

  std::shared_ptr<bake::BakeCache> cache_;
  std::shared_ptr<RedisBakeStore> shared_;
  uint64_t maxRays_;
  std::mutex mutex_;
  std::list<Geometry> geometries_;  // most recent first, a few models
  std::list<Derived> derived_;      // most recent first
  bool saidUnfitEntry_ = false;
};

}  // namespace lucent
