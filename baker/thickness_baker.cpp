#include "thickness_baker.h"

#include <chrono>
#include <cmath>

#include "dilation.h"
#include "uv_layout.h"
#include "vertex_points.h"

namespace lucent::bake {
namespace {

bool allPrimitivesHaveUvs(const Mesh& mesh, int material) {
  for (const MeshPrimitive& p : mesh.primitives)
    if (p.material == material && p.indexCount && !p.hasUv) return false;
  return true;
}

void checkBudget(size_t points, const Estimator& e, uint64_t maxRays) {
  const uint64_t rays = uint64_t(points) * uint64_t(e.samples);
  if (maxRays && rays > maxRays)
    throw BakeError("samples",
                    std::to_string(points) + " points x " + std::to_string(e.samples) + " samples would cast " + std::to_string(rays) +
                        " rays, more than the limit of " + std::to_string(maxRays) + "; lower the samples or the resolution",
                    true);
}

std::vector<glm::vec3> estimate(const OccluderScene& occluders, const std::vector<SurfacePoint>& points, const Estimator& e,
                                uint64_t maxRays, BakeResult& result, const std::function<void(double)>& progress) {
  checkBudget(points.size(), e, maxRays);
  std::atomic<uint64_t> rays{0};
  const double total = static_cast<double>(std::max<size_t>(points.size(), 1));
  std::vector<glm::vec3> t = occluders.thickness(points, e, rays, [&](size_t done) {
    if (progress) progress(done / total);
  });
  result.rays = rays;
  return t;
}

void bakeTexture(const OccluderScene& occluders, const UvLayout& layout, const Settings& s, const Estimator& e, BakeResult& result,
                 const std::function<void(double)>& progress) {
  const std::vector<glm::vec3> t = estimate(occluders, layout.points, e, s.maxRays, result, progress);
  const size_t texels = layout.texelPoint.size();
  result.map.clear();
  for (int c = 0; c < result.channels; ++c) {
    std::vector<float> plane(texels, 0.0f);
    std::vector<uint8_t> filled(texels, 0);
    for (size_t i = 0; i < texels; ++i) {
      if (layout.texelPoint[i] >= 0) {
        plane[i] = t[layout.texelPoint[i]][c];
        filled[i] = 1;
      }
    }
    dilate(plane, filled, layout.resolution, s.dilate);
    result.map.insert(result.map.end(), plane.begin(), plane.end());
  }
  result.resolution = layout.resolution;
}

void bakeVertices(const Mesh& mesh, const OccluderScene& occluders, int material, const Estimator& e, uint64_t maxRays, BakeResult& result,
                  const std::function<void(double)>& progress) {
  const VertexPoints welded = weldVertexPoints(mesh, material);
  const std::vector<glm::vec3> t = estimate(occluders, welded.points, e, maxRays, result, progress);
  const size_t vertices = mesh.positions.size();
  result.vertexValues.assign(vertices * result.channels, 0.0f);
  for (int c = 0; c < result.channels; ++c)
    for (size_t v = 0; v < welded.vertexPoint.size(); ++v)
      if (welded.vertexPoint[v] >= 0) result.vertexValues[c * vertices + v] = t[welded.vertexPoint[v]][c];
}

}  // namespace

void checkSettings(const Settings& s) {
  if (const auto problem = firstProblem(s)) throw BakeError(std::string(problem->first->name), problem->second);
}

bool materialHasTriangles(const Mesh& mesh, int material) {
  for (const MeshPrimitive& p : mesh.primitives)
    if (p.material == material && p.indexCount >= 3) return true;
  return false;
}

BakeResult bakeMaterial(const Mesh& mesh, const OccluderScene& occluders, int material, const Settings& s,
                        const std::function<void(double)>& progress) {
  const auto start = std::chrono::steady_clock::now();
  checkSettings(s);
  if (!materialHasTriangles(mesh, material)) throw BakeError("material", "the material draws no triangles: nothing to bake");
  BakeResult result;
  result.channels = channelsOf(s.law);
  result.maxDistance = s.maxDistance ? *s.maxDistance : 0.5 * boundingRadius(mesh);
  if (!(result.maxDistance > 0)) throw BakeError("maxDistance", "the model has no extent: every position is the same point");
  const Estimator e{s.samples, result.maxDistance, s.falloff, s.law, s.meanFreePath, s.sampling, s.seed, !occluders.closedFacingOut()};

  const bool hasUvs = allPrimitivesHaveUvs(mesh, material);
  if (s.mode == Mode::Texture && !hasUvs)
    throw BakeError("mode", "texture mode needs TEXCOORD_0 on every primitive of the material; use \"vertex\" or \"auto\"");
  if (s.mode != Mode::Vertex && hasUvs) {
    checkBudget(static_cast<size_t>(uvCoverage(mesh, material) * s.resolution * s.resolution), e, s.maxRays);
    UvLayout layout = rasterizeUvLayout(mesh, material, s.resolution);
    result.overlapFraction = layout.overlapFraction();
    const bool overlaps = result.overlapFraction > kMaxOverlapFraction;
    if (s.mode == Mode::Texture || !overlaps) {
      result.mode = Mode::Texture;
      if (overlaps)
        result.reason = std::to_string(int(std::round(100 * result.overlapFraction))) +
                        "% of the covered texels are covered twice (mirrored or stacked UVs): the first triangle keeps them";
      bakeTexture(occluders, layout, s, e, result, progress);
    } else {
      result.mode = Mode::Vertex;
      result.reason = "UVs overlap on " + std::to_string(int(std::round(100 * result.overlapFraction))) + "% of the covered texels";
      bakeVertices(mesh, occluders, material, e, s.maxRays, result, progress);
    }
  } else {
    result.mode = Mode::Vertex;
    if (s.mode == Mode::Auto) result.reason = "no TEXCOORD_0";
    bakeVertices(mesh, occluders, material, e, s.maxRays, result, progress);
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace lucent::bake
