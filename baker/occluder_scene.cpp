#include "occluder_scene.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "direction_sampler.h"
#include "position_key.h"

namespace lucent::bake {
namespace {

constexpr size_t kStream = 256;  // rays handed to Embree per call
constexpr float kInfinity = std::numeric_limits<float>::infinity();

void throwIfFailed(RTCDevice device, const char* what) {
  if (const RTCError e = rtcGetDeviceError(device); e != RTC_ERROR_NONE)
    throw std::runtime_error(std::string("Embree failed to ") + what + " (error " + std::to_string(static_cast<int>(e)) + ")");
}

// One task's rays: a fixed-size stream, refilled point by point.
class RayStream {
 public:
  RayStream(RTCScene scene, const Estimator& e) : scene_(scene), e_(e) {
    rtcInitIntersectContext(&context_);
    context_.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  }

  // Adds the rays of `point`; their weights accumulate into `sum`, a channel each.
  void add(const SurfacePoint& point, glm::dvec3& sum) {
    const glm::vec3 inward = -point.normal;
    const Frame frame(inward);
    const glm::vec3 origin = point.position + inward * (kRelativeRayOffset * std::max(point.magnitude, 1e-30f));
    const DirectionSampler sampler(e_.sampling, point.key, e_.seed);
    for (int i = 0; i < e_.samples; ++i) {
      const glm::vec3 d = frame.toWorld(cosineHemisphere(sampler.sample(static_cast<uint32_t>(i))));
      RTCRayHit& r = rays_[count_];
      r.ray = {};
      r.ray.org_x = origin.x, r.ray.org_y = origin.y, r.ray.org_z = origin.z;
      r.ray.dir_x = d.x, r.ray.dir_y = d.y, r.ray.dir_z = d.z;
      r.ray.tnear = 0;
      r.ray.tfar = e_.law == Law::Occlusion && e_.falloff == Falloff::None ? static_cast<float>(e_.maxDistance) : kInfinity;
      r.ray.mask = 0xffffffffu;
      r.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      owners_[count_] = &sum;
      if (++count_ == kStream) flush();
    }
  }

  void flush() {
    if (count_ == 0) return;
    cast_ += count_;
    if (e_.law == Law::Transmittance)
      flushTransmittance();
    else if (e_.falloff == Falloff::None)
      flushHitWithin();
    else
      flushLinear();
    count_ = 0;
  }

  uint64_t cast() const { return cast_; }

 private:
  // falloff none: a hit within maxDistance weighs 1; a miss weighs 1 only if the ray then
  // escapes the model altogether (a second, unbounded occlusion ray from maxDistance on).
  void flushHitWithin() {
    RTCRay rays[kStream];
    for (size_t i = 0; i < count_; ++i) rays[i] = rays_[i].ray;
    rtcOccluded1M(scene_, &context_, rays, static_cast<unsigned>(count_), sizeof(RTCRay));
    size_t misses = 0;
    glm::dvec3* missOwner[kStream];
    for (size_t i = 0; i < count_; ++i) {
      if (rays[i].tfar < 0) {
        *owners_[i] += 1.0;
      } else {
        rays[misses] = rays_[i].ray;
        rays[misses].tnear = static_cast<float>(e_.maxDistance);
        rays[misses].tfar = kInfinity;
        missOwner[misses++] = owners_[i];
      }
    }
    if (misses == 0 || !e_.escapesPossible) return;
    cast_ += misses;
    rtcOccluded1M(scene_, &context_, rays, static_cast<unsigned>(misses), sizeof(RTCRay));
    for (size_t i = 0; i < misses; ++i)
      if (rays[i].tfar >= 0) *missOwner[i] += 1.0;  // escaped: no inside behind the point
  }

  // The transmittance law: the nearest hit at d, the far side of the medium along the ray,
  // weighs exp(-d / meanFreePath) a channel; an escape weighs 1, as in the occlusion law.
  void flushTransmittance() {
    rtcIntersect1M(scene_, &context_, rays_, static_cast<unsigned>(count_), sizeof(RTCRayHit));
    for (size_t i = 0; i < count_; ++i) {
      const RTCRayHit& r = rays_[i];
      *owners_[i] += r.hit.geomID == RTC_INVALID_GEOMETRY_ID ? glm::dvec3(1) : glm::exp(-double(r.ray.tfar) / e_.meanFreePath);
    }
  }

  // falloff linear: the nearest hit at d weighs 1 - d/maxDistance; an escape weighs 1.
  void flushLinear() {
    rtcIntersect1M(scene_, &context_, rays_, static_cast<unsigned>(count_), sizeof(RTCRayHit));
    for (size_t i = 0; i < count_; ++i) {
      const RTCRayHit& r = rays_[i];
      if (r.hit.geomID == RTC_INVALID_GEOMETRY_ID)
        *owners_[i] += 1.0;
      else if (r.ray.tfar < e_.maxDistance)
        *owners_[i] += 1.0 - r.ray.tfar / e_.maxDistance;
    }
  }

  RTCScene scene_;
  const Estimator& e_;
  RTCIntersectContext context_;
  RTCRayHit rays_[kStream];
  glm::dvec3* owners_[kStream];
  size_t count_ = 0;
  uint64_t cast_ = 0;
};

uint64_t edgeKey(uint32_t a, uint32_t b) { return a < b ? (uint64_t(a) << 32) | b : (uint64_t(b) << 32) | a; }

bool isClosedFacingOut(const Mesh& mesh) {
  if (mesh.triangleCount() == 0) return false;
  // Weld by exact position, then count each undirected edge.
  PositionIndex<uint32_t> weldIndex;
  std::vector<uint32_t> weld(mesh.positions.size());
  for (size_t i = 0; i < mesh.positions.size(); ++i)
    weld[i] = weldIndex.try_emplace(positionKey(mesh.positions[i]), static_cast<uint32_t>(weldIndex.size())).first->second;
  std::unordered_map<uint64_t, int> edges;
  double volume = 0;
  size_t agree = 0, faces = 0;
  for (size_t t = 0; t < mesh.triangleCount(); ++t) {
    const uint32_t* v = &mesh.indices[3 * t];
    const uint32_t w[3] = {weld[v[0]], weld[v[1]], weld[v[2]]};
    if (w[0] == w[1] || w[1] == w[2] || w[2] == w[0]) continue;  // collapsed (a pole's fan): no surface
    for (int e = 0; e < 3; ++e) ++edges[edgeKey(w[e], w[(e + 1) % 3])];
    const glm::dvec3 a(mesh.positions[v[0]]), b(mesh.positions[v[1]]), c(mesh.positions[v[2]]);
    const glm::dvec3 face = glm::cross(b - a, c - a);
    volume += glm::dot(a, glm::cross(b, c));
    const glm::dvec3 n = glm::dvec3(mesh.normals[v[0]]) + glm::dvec3(mesh.normals[v[1]]) + glm::dvec3(mesh.normals[v[2]]);
    if (glm::dot(face, face) == 0) continue;
    ++faces;
    agree += glm::dot(face, n) > 0;
  }
  for (const auto& [edge, count] : edges)
    if (count != 2) return false;
  if (faces == 0) return false;
  const double agreement = double(agree) / faces;
  return volume > 0 ? agreement > 0.999 : agreement < 0.001;
}

}  // namespace

RTCDevice embreeDevice() {
  static RTCDevice device = [] {
    RTCDevice d = rtcNewDevice(nullptr);
    if (!d) throw std::runtime_error("Embree could not create a device");
    return d;
  }();
  return device;
}

OccluderScene::OccluderScene(const Mesh& mesh) {
  RTCDevice device = embreeDevice();
  scene_ = rtcNewScene(device);
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_MEDIUM);
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  // Embree reads vertices with 16-byte loads: the buffer it allocates is padded for that.
  auto* vertices = static_cast<float*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.positions.size()));
  auto* indices = static_cast<uint32_t*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(uint32_t), mesh.triangleCount()));
  throwIfFailed(device, "allocate the mesh");
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    vertices[3 * i] = mesh.positions[i].x;
    vertices[3 * i + 1] = mesh.positions[i].y;
    vertices[3 * i + 2] = mesh.positions[i].z;
  }
  std::copy(mesh.indices.begin(), mesh.indices.begin() + 3 * mesh.triangleCount(), indices);
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(scene_, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(scene_);
  throwIfFailed(device, "build the BVH");
  closedFacingOut_ = isClosedFacingOut(mesh);
}

OccluderScene::~OccluderScene() { rtcReleaseScene(scene_); }

std::vector<glm::vec3> OccluderScene::thickness(const std::vector<SurfacePoint>& points, const Estimator& estimator,
                                                std::atomic<uint64_t>& rays, const std::function<void(size_t)>& progress) const {
  std::vector<glm::vec3> t(points.size(), glm::vec3(0.0f));
  std::atomic<size_t> done{0};
  // About 4096 rays a task: enough to amortise the stream set-up, small enough to balance,
  // and to report progress (where a cancelled bake stops) every few milliseconds. The simple
  // partitioner keeps every task at the grain: the default one may hand a thread a range of
  // millions of rays, which a cancellation would wait for.
  const size_t grain = std::max<size_t>(1, 4096 / static_cast<size_t>(estimator.samples));
  tbb::parallel_for(
      tbb::blocked_range<size_t>(0, points.size(), grain),
      [&](const tbb::blocked_range<size_t>& range) {
        std::vector<glm::dvec3> sums(range.size(), glm::dvec3(0.0));
        auto stream = std::make_unique<RayStream>(scene_, estimator);
        for (size_t i = range.begin(); i < range.end(); ++i)
          if (glm::dot(points[i].normal, points[i].normal) > 0.5f) stream->add(points[i], sums[i - range.begin()]);
        stream->flush();
        for (size_t i = range.begin(); i < range.end(); ++i)
          t[i] = glm::vec3(glm::min(glm::dvec3(1.0), sums[i - range.begin()] / double(estimator.samples)));
        rays += stream->cast();
        const size_t finished = done += range.size();
        if (progress) progress(finished);
      },
      tbb::simple_partitioner());
  return t;
}

}  // namespace lucent::bake
