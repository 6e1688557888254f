// Run time against error for the thickness bake, and its ray rate against Embree's own.
// For StanfordBunny-5k (texture mode) and a closed-form sphere (vertex mode), for K = 4 ..
// 1024 rays a point: the bake's time and its RMS error against a reference (the bunny: the
// same bake with 16384 rays; the sphere: t = (D / 2r)^2), with independent random rays and
// with the Owen-scrambled Sobol sequence. Then the bake's Mrays/s beside a bare
// Embree call over the same points (64 cosine rays a point, mesh order; streams and packets), and the
// look of the map against maxDistance.
//   build/bench/bake_bench [resolution] [csv-path]     (default 512; writes bake_bench.csv)
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/file_resolver.h"
#include "direction_sampler.h"
#include "gltf/gltf_loader.h"
#include "occluder_scene.h"
#include "pipeline/thickness_bakes.h"
#include "thickness_baker.h"
#include "uv_layout.h"

namespace {

using namespace lucent;
using Clock = std::chrono::steady_clock;

// How the bare reference hands its rays to Embree: one stream of 256 single rays (flagged
// incoherent or coherent), or packets of 8 (a point's rays, one origin, eight directions).
enum class EmbreeCall { IncoherentStream, CoherentStream, Packet8 };
const char* nameOf(EmbreeCall c) {
  return c == EmbreeCall::IncoherentStream ? "rtcOccluded1M incoherent"
         : c == EmbreeCall::CoherentStream ? "rtcOccluded1M coherent"
                                           : "rtcOccluded8";
}

// The rays of a bare reference, filled point by point and traced kStream at a time.
class RawRays {
 public:
  RawRays(RTCScene scene, EmbreeCall call) : scene_(scene), call_(call) {
    rtcInitIntersectContext(&context_);
    context_.flags = call == EmbreeCall::IncoherentStream ? RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT : RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  }
  void add(const glm::vec3& o, const glm::vec3& d, float tfar) {
    RTCRay& r = rays_[n_];
    r = {};
    r.org_x = o.x, r.org_y = o.y, r.org_z = o.z, r.dir_x = d.x, r.dir_y = d.y, r.dir_z = d.z;
    r.tfar = tfar;
    r.mask = 0xffffffffu;
    if (++n_ == kStream) flush();
  }
  void flush() {
    if (call_ != EmbreeCall::Packet8) {
      rtcOccluded1M(scene_, &context_, rays_, static_cast<unsigned>(n_), sizeof(RTCRay));
    } else {
      for (size_t first = 0; first < n_; first += 8) traceEight(first, std::min<size_t>(8, n_ - first));
    }
    cast_ += n_;
    n_ = 0;
  }
  uint64_t cast() const { return cast_; }

 private:
  static constexpr size_t kStream = 256;
  void traceEight(size_t first, size_t count) {
    alignas(32) RTCRay8 packet{};
    alignas(32) int valid[8];
    for (size_t k = 0; k < 8; ++k) {
      const RTCRay& r = rays_[first + std::min(k, count - 1)];
      valid[k] = k < count ? -1 : 0;
      packet.org_x[k] = r.org_x, packet.org_y[k] = r.org_y, packet.org_z[k] = r.org_z;
      packet.dir_x[k] = r.dir_x, packet.dir_y[k] = r.dir_y, packet.dir_z[k] = r.dir_z;
      packet.tnear[k] = 0, packet.tfar[k] = r.tfar, packet.mask[k] = r.mask;
    }
    rtcOccluded8(valid, scene_, &context_, &packet);
  }
  RTCScene scene_;
  EmbreeCall call_;
  RTCIntersectContext context_;
  RTCRay rays_[kStream];
  size_t n_ = 0;
  uint64_t cast_ = 0;
};

// A bare reference: the same points, 64 directions a point from a plain hash, one occlusion
// ray each with tfar = maxDistance. What Embree alone reaches on these rays.
double rawMrays(const bake::OccluderScene& occluders, const std::vector<bake::SurfacePoint>& points, double maxDistance, EmbreeCall call) {
  constexpr int kRays = 64;
  std::atomic<uint64_t> cast{0};
  const auto start = Clock::now();
  tbb::parallel_for(tbb::blocked_range<size_t>(0, points.size(), 64), [&](const tbb::blocked_range<size_t>& range) {
    RawRays rays(occluders.handle(), call);
    for (size_t i = range.begin(); i < range.end(); ++i) {
      const bake::SurfacePoint& p = points[i];
      const bake::Frame frame(-p.normal);
      const glm::vec3 o = p.position - p.normal * (bake::kRelativeRayOffset * p.magnitude);
      for (int k = 0; k < kRays; ++k) {
        const uint32_t h = bake::hashCombine(static_cast<uint32_t>(i), static_cast<uint32_t>(k));
        rays.add(o, frame.toWorld(bake::cosineHemisphere({(h & 0xffff) / 65536.0f, (h >> 16) / 65536.0f})),
                 static_cast<float>(maxDistance));
      }
    }
    rays.flush();
    cast += rays.cast();
  });
  return cast / std::chrono::duration<double>(Clock::now() - start).count() * 1e-6;
}

double rms(const std::vector<float>& a, const std::vector<float>& b, const std::vector<int32_t>& use) {
  double e = 0;
  size_t n = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    if (!use.empty() && use[i] < 0) continue;
    e += (double(a[i]) - b[i]) * (double(a[i]) - b[i]);
    ++n;
  }
  return std::sqrt(e / std::max<size_t>(n, 1));
}

struct Subject {
  std::string name;
  bake::Mesh mesh;
  bake::Settings settings;
  std::vector<float> reference;
  std::vector<int32_t> mask;  // texture mode: covered texels only
};

Subject bunny(int resolution) {
  Warnings w;
  const std::string path = std::string(LUCENT_ASSETS_DIR) + "/StanfordBunny-5k/bunny.glb";
  DirectoryResolver files("");
  Subject s{"bunny-5k " + std::to_string(resolution) + "^2", bakeGeometryOf(*loadModel(readFile(path), path, files, w)).mesh, {}, {}, {}};
  s.settings.mode = bake::Mode::Texture;
  s.settings.resolution = resolution;
  s.settings.dilate = 0;
  s.mask = bake::rasterizeUvLayout(s.mesh, 0, resolution).texelPoint;
  return s;
}

// A lat-long sphere, 16k triangles, radius 1, maxDistance 1.2: t = 0.36 everywhere.
Subject sphere() {
  Subject s{"sphere (t = 0.36)", {}, {}, {}, {}};
  const int seg = 128, rings = 64;
  for (int i = 0; i <= rings; ++i) {
    for (int j = 0; j < seg; ++j) {
      const double th = std::numbers::pi * i / rings, ph = 2 * std::numbers::pi * j / seg;
      const double st = (i == 0 || i == rings) ? 0 : std::sin(th), ct = i == 0 ? 1 : i == rings ? -1 : std::cos(th);
      const glm::vec3 n(st * std::cos(ph), ct, st * std::sin(ph));
      s.mesh.positions.push_back(n);
      s.mesh.normals.push_back(n);
      s.mesh.uvs.emplace_back(0);
    }
  }
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < seg; ++j) {
      const uint32_t a = i * seg + j, b = i * seg + (j + 1) % seg, c = a + seg, d = b + seg;
      s.mesh.indices.insert(s.mesh.indices.end(), {a, b, c, b, d, c});
    }
  }
  s.mesh.primitives = {{0, static_cast<uint32_t>(s.mesh.indices.size()), 0, false}};
  s.settings.mode = bake::Mode::Vertex;
  s.settings.maxDistance = 1.2;
  return s;
}

const std::vector<float>& values(const bake::BakeResult& r) { return r.mode == bake::Mode::Texture ? r.map : r.vertexValues; }

}  // namespace

int main(int argc, char** argv) {
  const int resolution = argc > 1 ? std::atoi(argv[1]) : 512;
  const std::string csvPath = argc > 2 ? argv[2] : "bake_bench.csv";
  std::ofstream csv(csvPath);
  csv << "subject,sampling,K,seconds,rms,mrays\n";
  std::vector<Subject> subjects = {bunny(resolution), sphere()};
  for (Subject& s : subjects) {
    const bake::OccluderScene occluders(s.mesh);
    if (s.name.rfind("sphere", 0) == 0) {
      s.reference.assign(s.mesh.positions.size(), 0.36f);
    } else {
      bake::Settings ref = s.settings;
      ref.samples = 16384;
      ref.seed = 12345;
      const bake::BakeResult r = bake::bakeMaterial(s.mesh, occluders, 0, ref);
      s.reference = values(r);
      std::printf("%s: reference of 16384 rays a texel: %.1f s, %.1f Mrays/s\n", s.name.c_str(), r.seconds, r.rays / r.seconds * 1e-6);
    }
    std::printf("\n%s\n%6s | %10s %10s | %10s %10s | %8s\n", s.name.c_str(), "K", "indep s", "indep RMS", "sobol s", "sobol RMS",
                "Mrays/s");
    for (int k = 4; k <= 1024; k *= 2) {
      double seconds[2], error[2], mrays = 0;
      for (int sampling = 0; sampling < 2; ++sampling) {
        bake::Settings st = s.settings;
        st.samples = k;
        st.sampling = sampling == 0 ? bake::Sampling::Independent : bake::Sampling::LowDiscrepancy;
        const bake::BakeResult r = bake::bakeMaterial(s.mesh, occluders, 0, st);
        seconds[sampling] = r.seconds;
        error[sampling] = rms(values(r), s.reference, st.mode == bake::Mode::Texture ? s.mask : std::vector<int32_t>{});
        mrays = r.rays / r.seconds * 1e-6;
        csv << s.name << "," << (sampling == 0 ? "independent" : "sobol") << "," << k << "," << r.seconds << "," << error[sampling] << ","
            << mrays << "\n";
      }
      std::printf("%6d | %10.3f %10.5f | %10.3f %10.5f | %8.1f\n", k, seconds[0], error[0], seconds[1], error[1], mrays);
    }
  }

  // The ray rate side by side: the bake (64 rays, falloff none) and a bare stream.
  std::printf("\nray rate, 64 rays a point, in one run; raw: the fastest bare Embree call\n%-22s %12s %12s %8s  %s\n", "subject",
              "bake Mrays/s", "raw Mrays/s", "ratio", "each bare call, Mrays/s");
  for (Subject& s : subjects) {
    const bake::OccluderScene occluders(s.mesh);
    bake::Settings st = s.settings;
    st.samples = 64;
    const bake::BakeResult r = bake::bakeMaterial(s.mesh, occluders, 0, st);
    const std::vector<bake::SurfacePoint> points =
        st.mode == bake::Mode::Texture ? bake::rasterizeUvLayout(s.mesh, 0, st.resolution).points : [&] {
          std::vector<bake::SurfacePoint> p;
          for (size_t i = 0; i < s.mesh.positions.size(); ++i) p.push_back({s.mesh.positions[i], s.mesh.normals[i], 1.0f, uint32_t(i)});
          return p;
        }();
    double raw = 0;
    std::string each;
    for (EmbreeCall call : {EmbreeCall::IncoherentStream, EmbreeCall::CoherentStream, EmbreeCall::Packet8}) {
      const double rate = rawMrays(occluders, points, r.maxDistance, call);
      raw = std::max(raw, rate);
      each += std::string(each.empty() ? "" : ", ") + nameOf(call) + " " + std::to_string(rate).substr(0, 4);
    }
    const double bakeRate = r.rays / r.seconds * 1e-6;
    std::printf("%-22s %12.1f %12.1f %8.2f  %s\n", s.name.c_str(), bakeRate, raw, bakeRate / raw, each.c_str());
  }

  // What maxDistance does to the look of the bunny's map (64 rays).
  {
    Subject& s = subjects[0];
    const bake::OccluderScene occluders(s.mesh);
    const double radius = bake::boundingRadius(s.mesh);
    std::printf("\nbunny map against maxDistance (64 rays)\n%8s %8s %8s %10s %10s\n", "D/R", "mean t", "sd t", "% t<0.05", "% t>0.95");
    for (double f : {0.05, 0.1, 0.2, 0.35, 0.5, 1.0}) {
      bake::Settings st = s.settings;
      st.samples = 64;
      st.maxDistance = f * radius;
      const bake::BakeResult r = bake::bakeMaterial(s.mesh, occluders, 0, st);
      double sum = 0, sum2 = 0, lo = 0, hi = 0, n = 0;
      for (size_t i = 0; i < r.map.size(); ++i) {
        if (s.mask[i] < 0) continue;
        const double t = r.map[i];
        sum += t, sum2 += t * t, lo += t<0.05, hi += t> 0.95, ++n;
      }
      const double mean = sum / n;
      std::printf("%8.2f %8.3f %8.3f %10.1f %10.1f\n", f, mean, std::sqrt(sum2 / n - mean * mean), 100 * lo / n, 100 * hi / n);
    }
  }
  std::printf("\nwrote %s (plot: bench/plot_bake.sh %s)\n", csvPath.c_str(), csvPath.c_str());
  return 0;
}
