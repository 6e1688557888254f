// Shadows against closed forms (shading.md S1-S4): a cube above a ground plane, lit by each
// light type. Whether a ground point is in the cube's shadow is a ray-box test; away from the
// shadow's edge (two pixels) the direct term must be 0 inside it and the unshadowed value of
// the reference outside it, to 1e-3.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <gtest/gtest.h>

#include "gpu/shadow_views.h"
#include "gpu_test.h"
#include "model/procedural_mesh.h"
#include "reference_occluders.h"
#include "scene/resolved_scene.h"
#include "shading_reference.h"

namespace lucent::test {
namespace {

const glm::dvec3 kCubeCentre(0, 0.6, 0), kCubeHalf(0.4);

// Whether the segment from o along d (unit) within (0, tMax) meets the cube: the slab test.
bool meetsCube(glm::dvec3 o, glm::dvec3 d, double tMax) {
  double t0 = 1e-9, t1 = tMax;
  for (int axis = 0; axis < 3; ++axis) {
    const double lo = kCubeCentre[axis] - kCubeHalf[axis], hi = kCubeCentre[axis] + kCubeHalf[axis];
    if (std::abs(d[axis]) < 1e-15) {
      if (o[axis] < lo || o[axis] > hi) return false;
      continue;
    }
    double a = (lo - o[axis]) / d[axis], b = (hi - o[axis]) / d[axis];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  return t0 <= t1;
}

bool inShadow(const Light& light, glm::dvec3 p) {
  if (light.type == LightType::Directional) return meetsCube(p, -light.direction, std::numeric_limits<double>::max());
  const glm::dvec3 toLight = light.position - p;
  return meetsCube(p, glm::normalize(toLight), glm::length(toLight));
}

// Whether pixel (x, y) of a classified image (-1: not compared; else its class) is two pixels
// or more from any pixel of another class: away from an edge. The caller keeps (x, y) two
// pixels inside the image.
bool awayFromEdges(const std::vector<int>& classes, int width, int x, int y) {
  const size_t p = size_t(y) * width + x;
  if (classes[p] < 0) return false;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx)
      if (classes[p + dy * width + dx] != classes[p]) return false;
  return true;
}

std::shared_ptr<Model> cubeAboveGround() { return mergedModel({planeModel({0, 0, 0}, {0, 1, 0}, 6.0), boxModel(kCubeCentre, kCubeHalf)}); }

struct GroundCounts {
  size_t shadowed = 0, lit = 0, failures = 0;
  std::string firstFailure;
};

class CubeAboveGround : public GpuTest, public ::testing::WithParamInterface<std::string> {
 protected:
  GroundCounts compare(const std::string& light) {
    const auto model = cubeAboveGround();
    ResolvedScene scene;
    const RenderedFrame img = render(model,
                                     R"({"model": {"uri": "m"}, "camera": {"position": [0.5, 7, 2.5], "target": [0, 0, 0], "yfov": 45},
      "lights": [)" + light + R"(], "ambient": {"intensity": 0}, "environment": null,
      "materials": [{"match": "*", "baseColorFactor": [0.8, 0.8, 0.8, 1], "metallicFactor": 0, "roughnessFactor": 0.7}],
      "output": {"width": 160, "height": 160, "format": "exr", "antialias": "none", "aovs": ["position", "normal", "direct"]}})",
                                     &scene);
    const auto &position = layer(img, Aov::Position), &normal = layer(img, Aov::Normal), &direct = layer(img, Aov::Direct);
    const Light& l = scene.lights[0];
    const size_t n = size_t(img.width) * img.height;
    // -1: not the ground; else whether the cube shadows it.
    std::vector<int> state(n, -1);
    for (size_t p = 0; p < n; ++p)
      if (img.rgba[p * 4 + 3] == 1.0f && std::abs(at(position, p).y) < 1e-4 && at(normal, p).y > 0.999)
        state[p] = inShadow(l, at(position, p)) ? 1 : 0;
    GroundCounts counts;
    for (int y = 2; y < img.height - 2; ++y)
      for (int x = 2; x < img.width - 2; ++x) {
        if (!awayFromEdges(state, img.width, x, y)) continue;
        const size_t p = size_t(y) * img.width + x;
        const reference::SurfaceInputs s{at(position, p), at(normal, p), glm::dvec3(0.8), glm::dvec3(0), glm::dvec3(0), 0, 0.7, 1};
        const glm::dvec3 unshadowed = reference::shade(s, {}, scene).direct;
        const glm::dvec3 expected = state[p] == 1 ? glm::dvec3(0) : unshadowed;
        (state[p] == 1 ? counts.shadowed : counts.lit)++;
        for (int ch = 0; ch < 3; ++ch) {
          const double error = std::abs(direct[p * 4 + ch] - expected[ch]) / std::max(unshadowed[ch], 1e-6);
          if (error > 1e-3 && counts.failures++ == 0)
            counts.firstFailure = "pixel " + std::to_string(x) + "," + std::to_string(y) + (state[p] ? " (in shadow)" : " (lit)") +
                                  ": direct " + std::to_string(direct[p * 4 + ch]) + ", expected " + std::to_string(expected[ch]);
        }
      }
    return counts;
  }
};

TEST_P(CubeAboveGround, ShadowIsDarkInsideAndLambertOutside) {
  const GroundCounts c = compare(GetParam());
  EXPECT_GT(c.shadowed, 300u);
  EXPECT_GT(c.lit, 3000u);
  EXPECT_EQ(c.failures, 0u) << c.firstFailure << " (" << c.shadowed << " in shadow, " << c.lit << " lit)";
}

const char* const kLightNames[] = {"Directional", "SpotInsideBounds", "PointInsideBounds", "PointOutsideBounds"};

INSTANTIATE_TEST_SUITE_P(
    EveryLightType, CubeAboveGround,
    ::testing::Values(
        R"({"type": "directional", "direction": [1, -1, -0.6], "intensity": 3})",
        // Inside the model's bounding sphere: one view along its cone.
        R"({"type": "spot", "position": [2, 2.5, 0.5], "direction": [-0.6, -1, -0.2], "innerConeAngle": 45, "outerConeAngle": 55, "intensity": 40})",
        // Inside the bounding sphere: the six faces of a cube.
        R"({"type": "point", "position": [-1.5, 2, 0.8], "intensity": 30})",
        // Outside it: one view that just holds the sphere.
        R"({"type": "point", "position": [6, 6, 1], "intensity": 400})"),
    [](const auto& info) { return std::string(kLightNames[info.index]); });

// A real model's shadows on itself against a ray cast in double precision (the reference's S1,
// S3): where the ray says shadowed the direct term is dark, where it says lit it is the
// unshadowed value, at all but a few pixels away from shadow edges and terminators (two
// pixels): the few are small shadows that the PCF filter's 4x4 texels soften.
TEST_F(GpuTest, BunnyShadowsAgreeWithARayCast) {
  Warnings w;
  auto model = loadModelFile(assetsDir() + "/StanfordBunny-144k/bunny-144k.glb", w);
  ResolvedScene scene;
  const RenderedFrame img = render(model, R"({"model": {"uri": "m"}, "camera": {"frame": {"azimuth": 30, "elevation": 15}},
    "lights": [{"type": "directional", "direction": [-0.8, -0.5, -0.3], "intensity": 3}], "ambient": {"intensity": 0}, "environment": null,
    "materials": [{"match": "*", "baseColorFactor": [0.8, 0.8, 0.8, 1], "metallicFactor": 0, "roughnessFactor": 0.7}],
    "output": {"width": 160, "height": 160, "format": "exr", "antialias": "none", "aovs": ["position", "normal", "direct"]}})",
                                   &scene);
  const auto &position = layer(img, Aov::Position), &normal = layer(img, Aov::Normal), &direct = layer(img, Aov::Direct);
  const Light& light = scene.lights[0];
  const reference::Occluders occluders(*model);
  const ShadowViews views = shadowViews(scene.lights, model->bounds, scene.shadows.resolution, maxShadowViews(scene.shadows.resolution));
  const size_t n = size_t(img.width) * img.height;
  std::vector<int> lit(n, -1);  // -1: background; else the ray's visibility, 0 behind the terminator
  for (size_t p = 0; p < n; ++p) {
    if (img.rgba[p * 4 + 3] != 1.0f) continue;
    const double texel = views.views[0].texelAt(at(position, p), light.position);
    const bool facing = glm::dot(at(normal, p), -light.direction) > 0;
    lit[p] = facing && occluders.visibility(light, at(position, p), at(normal, p), texel) > 0 ? 1 : 0;
  }
  size_t compared = 0, shadowed = 0, disagreeing = 0;
  for (int y = 2; y < img.height - 2; ++y)
    for (int x = 2; x < img.width - 2; ++x) {
      if (!awayFromEdges(lit, img.width, x, y)) continue;
      const size_t p = size_t(y) * img.width + x;
      const reference::SurfaceInputs s{at(position, p), at(normal, p), glm::dvec3(0.8), glm::dvec3(0), glm::dvec3(0), 0, 0.7, 1};
      const double unshadowed = reference::shade(s, {}, scene).direct.g;
      if (unshadowed <= 0) continue;
      ++compared;
      shadowed += lit[p] == 0;
      if (std::abs(direct[p * 4 + 1] / unshadowed - lit[p]) > 0.5) ++disagreeing;
    }
  EXPECT_GT(compared, 4000u);
  EXPECT_GT(shadowed, 100u) << "lit from the side, the head shadows the back and the body the far legs";
  EXPECT_LT(double(disagreeing), 0.01 * double(compared)) << disagreeing << " of " << compared << " pixels";
  std::printf("bunny shadows: %zu of %zu pixels disagree with the ray cast, %zu in shadow\n", disagreeing, compared, shadowed);
}

// No light casts with shadows disabled, or where castShadows is false: no shadow pass runs.
TEST_F(GpuTest, ShadowsAreSkippedWhereNoLightCasts) {
  const auto model = cubeAboveGround();
  const std::string lights =
      R"("lights": [{"type": "directional", "direction": [0.3, -1, 0.2]}, {"type": "point", "position": [0, 3, 0]}])";
  auto scene = [&](const std::string& extra) {
    return R"({"model": {"uri": "m"}, )" + lights + extra + R"(, "output": {"width": 32, "height": 32}})";
  };
  // One orthographic view, and the six faces of a cube about the point light, inside the bounds.
  EXPECT_EQ(render(model, scene("")).stats.shadowViews, 7u);
  EXPECT_EQ(render(model, scene(R"(, "shadows": {"enabled": false})")).stats.shadowViews, 0u);
  const std::string noneCast =
      R"({"model": {"uri": "m"}, "lights": [{"type": "directional", "direction": [0.3, -1, 0.2], "castShadows": false}],
          "output": {"width": 32, "height": 32}})";
  EXPECT_EQ(render(model, noneCast).stats.shadowViews, 0u);
}

}  // namespace
}  // namespace lucent::test
