// Numerical stability: a grid of degenerate parameters, geometry, scales and cameras, each
// scene rendered twice (EXR with every AOV, on the Float G-buffer; PNG, on the Display one),
// and every frame sane: every channel of the image and of every AOV finite, radiance and the
// non-signed AOVs >= 0, alpha in [0, 1], normals unit or 0, a PNG's colour in [0, 1].
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gpu_test.h"
#include "model/procedural_mesh.h"

namespace lucent::test {
namespace {

namespace fs = std::filesystem;

// What is wrong with a frame, or "" when it is sane (the file's comment says what that is).
std::string insanity(const RenderedImage& img, bool display) {
  for (size_t i = 0; i < img.rgba.size(); ++i) {
    const float v = img.rgba[i];
    if (!std::isfinite(v)) return "image value " + std::to_string(i) + " is " + std::to_string(v);
    if (v < 0 || ((i % 4 == 3 || display) && v > 1)) return "image value " + std::to_string(i) + " out of range: " + std::to_string(v);
  }
  for (const auto& [aov, data] : img.aovs)
    for (size_t p = 0; p < data.size() / 4; ++p) {
      const float* v = &data[p * 4];
      for (int c = 0; c < 4; ++c)
        if (!std::isfinite(v[c])) return std::string(aovName(aov)) + " pixel " + std::to_string(p) + " is not finite";
      const bool signedAov = aov == Aov::Position || aov == Aov::Normal;
      if (!signedAov && (v[0] < 0 || v[1] < 0 || v[2] < 0))
        return std::string(aovName(aov)) + " pixel " + std::to_string(p) + " is negative";
      const double length = std::sqrt(double(v[0]) * v[0] + double(v[1]) * v[1] + double(v[2]) * v[2]);
      if (aov == Aov::Normal && length != 0 && std::abs(length - 1) > 1e-3)
        return "normal pixel " + std::to_string(p) + " has length " + std::to_string(length);
    }
  return "";
}

const char* const kEveryAov = R"(["albedo", "normal", "position", "depth", "thickness", "translucency", "direct", "ambient", "emission"])";

// A scene of the grid: the JSON members of camera, lights and the material override.
struct GridScene {
  std::string camera = R"({"frame": {"azimuth": 20}})";
  std::string lights = R"([{"type": "directional", "direction": [0.1, -0.2, 1], "intensity": 3}])";
  std::string material = R"("translucency": {"thickness": {"value": 0.5}})";

  std::string json(bool exr) const {
    return R"({"model": {"uri": "x"}, "camera": )" + camera + R"(, "lights": )" + lights +
           R"(, "materials": [{"match": "*", "metallicFactor": 0, "roughnessFactor": 0.5, )" + material +
           R"(}], "output": {"width": 32, "height": 32, )" +
           (exr ? std::string(R"("format": "exr", "aovs": )") + kEveryAov : std::string(R"("format": "png")")) + "}}";
  }
};

class StressGrid : public GpuTest {
 protected:
  // Renders `scene` as EXR and as PNG and expects both sane. Returns the EXR's brightest
  // channel and the pixels it covers, by which a test knows its grid reached what it meant to.
  struct Reach {
    float brightest = 0;
    size_t covered = 0;
  };
  Reach expectSane(const std::shared_ptr<const Model>& model, const GridScene& scene, const std::string& what) {
    Reach reach;
    for (bool exr : {true, false}) {
      const RenderedFrame img = render(model, scene.json(exr));
      const std::string problem = insanity(img, !exr);
      EXPECT_EQ(problem, "") << what << (exr ? " (exr)" : " (png)") << "\n" << scene.json(exr);
      ++rendered_;
      for (size_t i = 0; exr && i < img.rgba.size(); ++i) {
        if (i % 4 != 3) reach.brightest = std::max(reach.brightest, img.rgba[i]);
        if (i % 4 == 3 && img.rgba[i] > 0) ++reach.covered;
      }
    }
    return reach;
  }
  // Every test states how many scenes its grid holds, and checks that each was rendered twice.
  void expectRendered(size_t scenes) {
    EXPECT_EQ(rendered_, 2 * scenes);
    RecordProperty("scenes", static_cast<int>(scenes));
  }

 private:
  size_t rendered_ = 0;
};

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

std::string vec3(double x, double y, double z) { return "[" + number(x) + ", " + number(y) + ", " + number(z) + "]"; }

// Every combination of the translucency parameters at the schema's bounds, with a thickness of
// exactly 0 and exactly 1, under the faintest and the brightest light the schema allows.
TEST_F(StressGrid, TranslucencyAtTheSchemaBounds) {
  auto model = sphereModel({0, 0, 0}, 1.0, 24);
  float brightest = 0;
  for (int corner = 0; corner < 32; ++corner)
    for (double thickness : {0.0, 1.0})
      for (const char* light : {R"({"type": "directional", "direction": [0, 0, 1], "intensity": 1e-30, "translucencyScale": 0})",
                                R"({"type": "point", "position": [0, 0, -3], "intensity": 1e12, "translucencyScale": 1e9})"}) {
        GridScene s;
        s.lights = std::string("[") + light + "]";
        auto bound = [&](int bit, const char* low, const char* high) { return (corner >> bit & 1) ? high : low; };
        s.material = std::string(R"("translucency": {"power": )") + bound(0, "0", "1e6") + R"(, "distortion": )" +
                     bound(1, "-1e15", "1e15") + R"(, "ambient": )" + bound(2, "0", "1e9") + R"(, "scale": )" + bound(3, "0", "1e9") +
                     R"(, "tint": )" + bound(4, "[0, 0, 0]", "[1e9, 1e9, 1e9]") + R"(, "thickness": {"value": )" + number(thickness) + "}}";
        brightest = std::max(brightest, expectSane(model, s, "translucency corner " + std::to_string(corner)).brightest);
      }
  EXPECT_GT(brightest, 1e30f) << "the brightest corner reaches radiance beyond any half or 8-bit range";
  expectRendered(32 * 2 * 2);
}

// Models from 1e-4 to 1e5 scene units, framed and through explicit cameras (near and far at
// the schema's extremes among them), each under every light type, at the surface and inside.
TEST_F(StressGrid, ScalesCamerasAndLights) {
  for (double r : {1e-4, 1e-2, 1.0, 1e2, 1e5}) {
    auto model = sphereModel({0, 0, 0}, r, 24);
    const std::vector<std::string> cameras = {
        R"({"frame": {"azimuth": 20}})",
        R"({"frame": {"azimuth": -160, "elevation": 89.9, "padding": 0}})",
        R"({"position": )" + vec3(0, 0, 3 * r) + R"(, "target": [0, 0, 0]})",
        R"({"position": )" + vec3(0, r, 3 * r) + R"(, "target": [0, 0, 0], "near": 1e-15, "far": 1e15})",
        R"({"position": )" + vec3(0, 0, 3 * r) + R"(, "target": [0, 0, 0], "projection": "orthographic", "ymag": )" + number(r) +
            R"(, "near": 1e-15, "far": 1e15})",
        R"({"position": )" + vec3(0, 0, 0.5 * r) + R"(, "target": [0, 0, 0], "yfov": 179.9})",  // inside the model
    };
    const std::vector<std::string> lights = {
        R"([{"type": "point", "position": )" + vec3(0, 0, r) + R"(, "intensity": 10}])",  // on the surface
        R"([{"type": "point", "position": [0, 0, 0], "intensity": 10, "range": 1e15}])",  // inside
        R"([{"type": "point", "position": )" + vec3(0, 0, -2 * r) + R"(, "range": 1e-15}])",
        R"([{"type": "spot", "position": )" + vec3(0, 3 * r, 0) +
            R"(, "direction": [0, -1, 0], "innerConeAngle": 0, "outerConeAngle": 1e-9, "intensity": 1e12}])",
        R"([{"type": "spot", "position": )" + vec3(0, 0, -3 * r) +
            R"(, "direction": [0, 0, 1], "innerConeAngle": 89.999, "outerConeAngle": 90}])",
        R"([{"type": "directional", "direction": [0, 0, 1], "intensity": 1e12}])",
    };
    for (const std::string& camera : cameras)
      for (const std::string& light : lights) {
        GridScene s;
        s.camera = camera;
        s.lights = light;
        const Reach reach = expectSane(model, s, "radius " + number(r));
        if (camera == cameras.front()) {
          EXPECT_GT(reach.covered, 100u) << "the framing camera sees the model at radius " << r;
        }
      }
  }
  expectRendered(5 * 6 * 6);
}

// A camera inside a closed model, at the extremes of its field of view and magnification;
// the model single-sided (culled: the background) and double-sided (the inside drawn).
TEST_F(StressGrid, CameraInsideTheModel) {
  for (bool doubleSided : {false, true}) {
    auto model = sphereModel({0, 0, 0}, 1.0, 24);
    model->materials[0].doubleSided = doubleSided;
    struct Camera {
      const char* json;
      bool seesTheInside;  // every pixel on the model, when it is double-sided (nothing nearer than `near`)
    };
    for (const Camera& camera :
         {Camera{R"({"position": [0, 0, 0], "target": [0, 0, -1], "yfov": 1e-6})", true},
          Camera{R"({"position": [0, 0, 0], "target": [0, 0, -1], "yfov": 179.999, "near": 1e-15})", true},
          Camera{R"({"position": [0, 0, 0.1], "target": [0, 0, -1], "projection": "orthographic", "ymag": 1e-12})", false},
          Camera{R"({"position": [0, 0, 0.1], "target": [0, 0, -1], "projection": "orthographic", "ymag": 1e15})", false}})
      for (const char* material : {R"("translucency": {"thickness": {"value": 1}})", R"("emissiveFactor": [1e9, 1e9, 1e9])"}) {
        GridScene s;
        s.camera = camera.json;
        s.material = material;
        const Reach reach = expectSane(model, s, camera.json);
        if (doubleSided && camera.seesTheInside) {
          EXPECT_EQ(reach.covered, 32u * 32u) << camera.json;
        }
      }
  }
  expectRendered(2 * 4 * 2);
}

// A glTF mesh as a test writes it: positions, and optionally normals, tangents, UVs and indices.
struct MeshArrays {
  std::vector<float> positions, normals, tangents, uvs;
  std::vector<uint32_t> indices;  // empty: not indexed
};

// A regular octahedron of radius 1: closed, with unit normals, tangents and UVs.
MeshArrays octahedron() {
  MeshArrays m;
  const float corners[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const auto& c : corners) {
    m.positions.insert(m.positions.end(), c, c + 3);
    m.normals.insert(m.normals.end(), c, c + 3);
    m.tangents.insert(m.tangents.end(), {c[1] + c[2], -c[0], 0, 1});
    m.uvs.insert(m.uvs.end(), {0.5f + 0.5f * c[0], 0.5f + 0.5f * c[1]});
  }
  m.indices = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
  return m;
}

// Writes `m` as <name>.gltf and <name>.bin in `dir`, with a normal texture when the mesh has
// tangents (so that they are read), and returns the .gltf's path.
std::string writeMesh(const fs::path& dir, const std::string& name, const MeshArrays& m) {
  using nlohmann::json;
  std::ofstream bin(dir / (name + ".bin"), std::ios::binary);
  json gltf = {{"asset", {{"version", "2.0"}}}, {"bufferViews", json::array()}, {"accessors", json::array()}};
  size_t offset = 0;
  // Appends `bytes` to the buffer as a view and an accessor; returns the accessor's index.
  auto add = [&](const void* data, size_t bytes, size_t count, const char* type, int componentType) {
    bin.write(static_cast<const char*>(data), std::streamsize(bytes));
    gltf["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}});
    gltf["accessors"].push_back(
        {{"bufferView", gltf["bufferViews"].size() - 1}, {"componentType", componentType}, {"count", count}, {"type", type}});
    offset += bytes;
    return gltf["accessors"].size() - 1;
  };
  json primitive = {{"attributes", json::object()}, {"material", 0}};
  auto attribute = [&](const char* semantic, const std::vector<float>& values, size_t components, const char* type) {
    if (!values.empty()) primitive["attributes"][semantic] = add(values.data(), values.size() * 4, values.size() / components, type, 5126);
  };
  attribute("POSITION", m.positions, 3, "VEC3");
  gltf["accessors"][0]["min"] = {-1, -1, -1};
  gltf["accessors"][0]["max"] = {1, 1, 1};
  attribute("NORMAL", m.normals, 3, "VEC3");
  attribute("TANGENT", m.tangents, 4, "VEC4");
  attribute("TEXCOORD_0", m.uvs, 2, "VEC2");
  if (!m.indices.empty()) primitive["indices"] = add(m.indices.data(), m.indices.size() * 4, m.indices.size(), "SCALAR", 5125);
  gltf["buffers"] = {{{"uri", name + ".bin"}, {"byteLength", offset}}};
  gltf["meshes"] = {{{"primitives", {primitive}}}};
  gltf["nodes"] = {{{"mesh", 0}}};
  gltf["scenes"] = {{{"nodes", {0}}}};
  gltf["materials"] = {json::object()};
  if (!m.tangents.empty()) {
    fs::copy_file(assetsDir() + "/BoxTextured/glTF/CesiumLogoFlat.png", dir / "normal.png", fs::copy_options::overwrite_existing);
    gltf["materials"][0]["normalTexture"] = {{"index", 0}};
    gltf["images"] = {{{"uri", "normal.png"}}};
    gltf["textures"] = {{{"source", 0}}};
  }
  std::ofstream(dir / (name + ".gltf")) << gltf.dump();
  return (dir / (name + ".gltf")).string();
}

// Degenerate geometry from files, each drawn opaque and translucent, lit from the front and
// from behind.
TEST_F(StressGrid, DegenerateGeometryFromFiles) {
  const ScratchDirectory scratch("lucent-stress");
  const float nan = std::nanf("");
  std::vector<std::pair<std::string, MeshArrays>> meshes;
  auto variant = [&](const std::string& name, auto change) {
    MeshArrays m = octahedron();
    change(m);
    meshes.emplace_back(name, m);
  };
  variant("zero-area-triangles", [](MeshArrays& m) {
    m.indices.insert(m.indices.end(), {0, 0, 0, 1, 1, 2, 0, 1, 1});         // repeated corners
    m.positions.insert(m.positions.end(), {0, 0, 0, 0.5f, 0, 0, 1, 0, 0});  // three collinear points
    m.normals.insert(m.normals.end(), {0, 0, 1, 0, 0, 1, 0, 0, 1});
    m.tangents.insert(m.tangents.end(), {1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1});
    m.uvs.insert(m.uvs.end(), {0, 0, 0, 0, 0, 0});
    m.indices.insert(m.indices.end(), {6, 7, 8});
  });
  variant("nan-normals", [&](MeshArrays& m) { std::fill(m.normals.begin(), m.normals.end(), nan); });
  variant("zero-normals", [](MeshArrays& m) { std::fill(m.normals.begin(), m.normals.end(), 0.0f); });
  variant("nan-tangents", [&](MeshArrays& m) { std::fill(m.tangents.begin(), m.tangents.end(), nan); });
  variant("zero-tangents", [](MeshArrays& m) { std::fill(m.tangents.begin(), m.tangents.end(), 0.0f); });
  variant("nan-uvs", [&](MeshArrays& m) { std::fill(m.uvs.begin(), m.uvs.end(), nan); });
  variant("duplicate-vertices", [](MeshArrays& m) {
    const size_t n = m.positions.size() / 3;
    auto twice = [](std::vector<float>& v) { v.insert(v.end(), v.begin(), v.end()); };
    twice(m.positions), twice(m.normals), twice(m.tangents), twice(m.uvs);
    for (size_t i = 0; i < m.indices.size(); i += 2) m.indices[i] += uint32_t(n);  // every other corner from the copy
  });
  variant("single-triangle", [](MeshArrays& m) { m.indices = {0, 2, 4}; });
  variant("unindexed-without-normals", [](MeshArrays& m) {
    MeshArrays flat;
    for (uint32_t i : m.indices) flat.positions.insert(flat.positions.end(), &m.positions[i * 3], &m.positions[i * 3 + 3]);
    m = flat;
  });
  for (const auto& [name, mesh] : meshes) {
    Warnings warnings;
    const auto model = loadModelFile(writeMesh(scratch.path(), name, mesh), warnings);
    for (const char* material : {R"("baseColorFactor": [0.8, 0.8, 0.8, 1])", R"("translucency": {"thickness": {"value": 1}})"})
      for (const char* light : {R"([{"type": "directional", "direction": [-0.3, -0.2, -1]}])",
                                R"([{"type": "point", "position": [0, 0, -3], "intensity": 20}])"}) {
        GridScene s;
        s.material = material;
        s.lights = light;
        EXPECT_GT(expectSane(model, s, name).covered, 0u) << name << " is drawn";
      }
  }
  expectRendered(9 * 2 * 2);
}

TEST_F(StressGrid, NoLightsAndNoTranslucencyRender) {
  auto model = sphereModel({0, 0, 0}, 1.0, 16);
  const RenderedFrame img = render(model, R"({"model": {"uri": "x"}, "lights": [], "output": {"width": 32, "height": 32}})");
  EXPECT_EQ(insanity(img, true), "");
  EXPECT_FALSE(img.stats.translucencyPath);
  EXPECT_EQ(img.stats.lightTilePairs, 0u);
}

TEST_F(StressGrid, SkipsTranslucencyWhereNoTileNeedsIt) {
  auto model = sphereModel({0, 0, 0}, 1.0, 32);
  const RenderedFrame opaque = render(model, R"({"model": {"uri": "x"}, "output": {"width": 64, "height": 64}})");
  EXPECT_FALSE(opaque.stats.translucencyPath);
  EXPECT_EQ(opaque.stats.tilesTranslucent, 0u);
  const RenderedFrame translucent = render(
      model,
      R"({"model": {"uri": "x"}, "materials": [{"match": "*", "translucency": {"thickness": {"value": 1}}}], "output": {"width": 64, "height": 64}})");
  EXPECT_TRUE(translucent.stats.translucencyPath);
  EXPECT_GT(translucent.stats.tilesTranslucent, 0u);
  EXPECT_EQ(translucent.stats.tilesTranslucent, translucent.stats.tilesShaded);
}

TEST_F(StressGrid, CullsLightsOutOfRangePerTile) {
  auto model = sphereModel({0, 0, 0}, 1.0, 32);
  const RenderedFrame img = render(model, R"({"model": {"uri": "x"}, "camera": {"position": [0, 0, 5], "target": [0, 0, 0]},
    "lights": [{"type": "point", "position": [1.2, 0, 0.5], "intensity": 5, "range": 0.6},
               {"type": "directional", "direction": [0, 0, -1]}],
    "output": {"width": 128, "height": 128}})");
  EXPECT_GT(img.stats.tilesShaded, 4u);
  // The directional light reaches every tile; the short-range point light only a few.
  EXPECT_LT(img.stats.lightTilePairs, 2 * img.stats.tilesShaded);
  EXPECT_GT(img.stats.lightTilePairs, img.stats.tilesShaded);
}

TEST_F(StressGrid, RerenderReusesGpuScene) {
  auto model = sphereModel({0, 0, 0}, 1.0, 16);
  render(model, R"({"model": {"uri": "x"}, "output": {"width": 32, "height": 32}})");
  const RenderedFrame second = render(
      model,
      R"({"model": {"uri": "x"}, "materials": [{"match": "*", "translucency": {"thickness": {"value": 1}}}], "output": {"width": 32, "height": 32}})");
  EXPECT_TRUE(second.stats.gpuSceneReused);
}

TEST_F(StressGrid, SameSceneGivesSameBits) {
  auto model = sphereModel({0, 0, 0}, 1.0, 24);
  const std::string s =
      R"({"model": {"uri": "x"}, "materials": [{"match": "*", "translucency": {"thickness": {"value": 0.6}}}], "output": {"width": 40, "height": 40, "antialias": "ssaa4"}})";
  // A decoy between them (another camera): the second frame is drawn, not re-shaded.
  const RenderedFrame first = render(model, s);
  render(model,
         R"({"model": {"uri": "x"}, "camera": {"frame": {"azimuth": 90}}, "output": {"width": 40, "height": 40, "antialias": "ssaa4"}})");
  const RenderedFrame second = render(model, s);
  EXPECT_FALSE(second.stats.gbufferReused);
  EXPECT_EQ(first.rgba, second.rgba);
}

}  // namespace
}  // namespace lucent::test
