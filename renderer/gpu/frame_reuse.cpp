#include "gpu/frame_reuse.h"

#include <type_traits>

namespace lucent {
namespace {

// Appends the bytes of `value`: the structs of gpu_types.h have no padding (its static_asserts),
// so equal values give equal bytes.
template <typename T>
void append(DrawnInputs& key, const T& value) {
  static_assert(std::is_trivially_copyable_v<T>);
  key.append(reinterpret_cast<const char*>(&value), sizeof(T));
}

void appendBlended(DrawnInputs& key, const std::vector<bool>& blended) {
  append(key, blended.size());
  for (bool b : blended) key.push_back(b ? '\1' : '\0');
}

}  // namespace

gpu::MaterialData gbufferMaterial(gpu::MaterialData m) {
  const gpu::MaterialData defaults;
  m.translucency = defaults.translucency;
  m.wrap = defaults.wrap;
  m.diffuseScale = defaults.diffuseScale;
  m.unlit = defaults.unlit;
  return m;
}

// shadow.frag cuts a masked caster by its alpha (base colour factor x texture x vertex colour)
// against its cutoff; castingFaces follows doubleSided; the pipeline variant, whether any slot
// is textured. The material's look is none of these.
gpu::MaterialData casterMaterial(gpu::MaterialData m) {
  const gpu::MaterialData defaults;
  m = gbufferMaterial(m);
  m.baseColorFactor = glm::vec4(glm::vec3(defaults.baseColorFactor), m.baseColorFactor.a);
  m.emissive = defaults.emissive;
  m.metallic = defaults.metallic;
  m.roughness = defaults.roughness;
  m.tint = defaults.tint;
  m.thickness = defaults.thickness;
  return m;
}

DrawnInputs gbufferInputs(uint64_t gpuScene, const gpu::FrameData& frame, const std::vector<gpu::MaterialData>& materials,
                          const std::vector<bool>& blended) {
  gpu::FrameData camera = frame;
  camera.ambient = glm::vec3(0);
  camera.minLightDistanceSq = 0;
  camera.lightCount = 0;
  camera.environment = glm::vec4(0);
  for (glm::vec4& c : camera.irradianceSh) c = glm::vec4(0);
  DrawnInputs key;
  append(key, gpuScene);
  append(key, camera);
  for (const gpu::MaterialData& m : materials) append(key, gbufferMaterial(m));
  appendBlended(key, blended);
  return key;
}

DrawnInputs shadowInputs(uint64_t gpuScene, const std::vector<gpu::ShadowView>& views, const std::vector<gpu::MaterialData>& materials,
                         const std::vector<bool>& blended) {
  DrawnInputs key;
  append(key, gpuScene);
  append(key, views.size());
  for (const gpu::ShadowView& v : views) append(key, v);
  for (const gpu::MaterialData& m : materials) append(key, casterMaterial(m));
  appendBlended(key, blended);
  return key;
}

}  // namespace lucent
