#pragma once
// OccluderScene: every triangle of the model in one Embree 3 scene (MEDIUM BVH, robust
// watertight intersection so that no ray slips through a shared edge or vertex), built
// once per bake, and the thickness estimator of baking.md traced against it in ray
// streams (rtcOccluded1M / rtcIntersect1M) over oneTBB tasks.
#include <atomic>
#include <functional>
#include <memory>
#include <vector>

#include <embree3/rtcore.h>

#include "bake_mesh.h"
#include "core/bake_settings.h"
#include "surface_point.h"

namespace lucent::bake {

struct Estimator {
  int samples = 64;
  double maxDistance = 1;
  Falloff falloff = Falloff::None;
  Law law = Law::Occlusion;
  glm::dvec3 meanFreePath{1};  // transmittance: model units
  Sampling sampling = Sampling::LowDiscrepancy;
  uint32_t seed = 0;
  // false when no ray can leave the model (a closed mesh whose normals face out): the
  // escape test of falloff none, a second unbounded ray for every miss, is then skipped.
  bool escapesPossible = true;
};

// Ray origins are moved into the surface by this fraction of the point's magnitude: about
// 64 float ulps, well past the error of the interpolated position and of Embree's hit
// distance, at any scale of coordinates.
inline constexpr float kRelativeRayOffset = 0x1p-17f;

class OccluderScene {
 public:
  explicit OccluderScene(const Mesh& mesh);
  ~OccluderScene();
  OccluderScene(const OccluderScene&) = delete;
  OccluderScene& operator=(const OccluderScene&) = delete;

  // t(p) for every point (baking.md), R G B (occlusion: the same in each). A point without a
  // unit normal (every triangle at it degenerate) casts no ray: t = 0. `rays` counts the rays
  // cast; `progress` is called, from any worker thread, with the number of points finished.
  std::vector<glm::vec3> thickness(const std::vector<SurfacePoint>& points, const Estimator& estimator, std::atomic<uint64_t>& rays,
                                   const std::function<void(size_t)>& progress = {}) const;

  RTCScene handle() const { return scene_; }

  // Every edge, once vertices are welded by position, is shared by exactly two triangles,
  // and the normals face out (they agree with the winding, and the winding encloses a
  // positive volume, or both are reversed): a ray into the surface cannot escape.
  bool closedFacingOut() const { return closedFacingOut_; }

 private:
  RTCScene scene_ = nullptr;
  bool closedFacingOut_ = false;
};

// The process's Embree device (created on first use).
RTCDevice embreeDevice();

}  // namespace lucent::bake
