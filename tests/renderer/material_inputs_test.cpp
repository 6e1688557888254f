// Material inputs that come from the glTF file, checked through the G-buffer AOVs against
// their definitions: KHR_texture_transform (glTF spec: uv' = T * R * S * uv), a glTF
// camera (the same image as the explicit camera it describes), and KHR_materials_volume
// (scene.md: t = attenuationColor ^ (thickness / attenuationDistance)).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include <gtest/gtest.h>

#include "gltf/specular_glossiness.h"
#include "gpu_test.h"
#include "image/image_output.h"
#include "image/png_encoder.h"
#include "model/procedural_mesh.h"

namespace lucent::test {
namespace {

namespace fs = std::filesystem;

struct QuadGltf {
  std::string material;    // the one material
  std::string topLevel;    // more top-level members (images, textures), each with a leading comma
  std::string cameraNode;  // a second node, with camera 0, when not empty
  bool tangents = false;   // TANGENT (1, 0, 0, 1): along u, as glTF's frame of this UV has it
};

// quad.bin's buffer, views and accessors: positions, normals, UVs, indices, and the tangents.
const char* const kQuadAccessors = R"("buffers": [{"uri": "quad.bin", "byteLength": 204}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 48},
                    {"buffer": 0, "byteOffset": 96, "byteLength": 32}, {"buffer": 0, "byteOffset": 128, "byteLength": 12},
                    {"buffer": 0, "byteOffset": 140, "byteLength": 64}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [-1, -1, 0], "max": [1, 1, 0]},
                  {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
                  {"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2"},
                  {"bufferView": 3, "componentType": 5123, "count": 6, "type": "SCALAR"},
                  {"bufferView": 4, "componentType": 5126, "count": 4, "type": "VEC4"}],)";

// A 2 x 2 quad in the z = 0 plane facing +z, with UVs (x + 1) / 2, (1 - y) / 2, written as
// a .gltf + .bin in `dir`.
std::string writeQuad(const fs::path& dir, const QuadGltf& q) {
  const float positions[] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
  const float normals[] = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  const float uvs[] = {0, 1, 1, 1, 1, 0, 0, 0};
  const uint16_t indices[] = {0, 1, 2, 0, 2, 3};
  const float tangents[] = {1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1};
  std::ofstream bin(dir / "quad.bin", std::ios::binary);
  bin.write(reinterpret_cast<const char*>(positions), sizeof positions);
  bin.write(reinterpret_cast<const char*>(normals), sizeof normals);
  bin.write(reinterpret_cast<const char*>(uvs), sizeof uvs);
  bin.write(reinterpret_cast<const char*>(indices), sizeof indices);
  bin.write(reinterpret_cast<const char*>(tangents), sizeof tangents);
  bin.close();
  const bool camera = !q.cameraNode.empty();
  std::ofstream(dir / "quad.gltf") << R"({"asset": {"version": "2.0"}, "extensionsUsed": ["KHR_texture_transform", "KHR_materials_volume"],
    )" << kQuadAccessors << R"(
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2)"
                                   << (q.tangents ? R"(, "TANGENT": 4)" : "") << R"(}, "indices": 3, "material": 0}]}],
    "materials": [)" << q.material << "], \"nodes\": [{\"mesh\": 0}"
                                   << (camera ? ", " + q.cameraNode : "") << "], \"scenes\": [{\"nodes\": [0" << (camera ? ", 1" : "")
                                   << "]}]"
                                   << (camera ? R"(, "cameras": [{"type": "perspective", "perspective": {"yfov": 0.7, "znear": 0.1}}])"
                                              : "")
                                   << q.topLevel << "}";
  return (dir / "quad.gltf").string();
}

class MaterialInputs : public GpuTest {
 protected:
  std::shared_ptr<const Model> load(const std::string& path) {
    Warnings w;
    return loadModelFile(path, w);
  }
  const ScratchDirectory scratch{"lucent-material-inputs"};
  const fs::path& dir = scratch.path();
};

constexpr int kMap = 64;
const float kQuadrant[4] = {0.2f, 0.4f, 0.6f, 0.8f};  // (u < .5, v < .5), (u >= .5, v < .5), ...

TEST_F(MaterialInputs, TextureTransformFollowsTheGltfMatrix) {
  std::vector<float> map(kMap * kMap);
  for (int y = 0; y < kMap; ++y)
    for (int x = 0; x < kMap; ++x) map[y * kMap + x] = kQuadrant[(x >= kMap / 2) + 2 * (y >= kMap / 2)];
  writeFileAtomically((dir / "quadrants.png").string(), encodeMap(map, kMap, ImageFormat::Png, 8));
  const double ox = 0.1, oy = 0.2, rotation = 0.4, sx = 1.5, sy = 0.75;
  auto model = load(writeQuad(dir, {R"({"pbrMetallicRoughness": {"baseColorTexture": {"index": 0, "extensions": {"KHR_texture_transform":
      {"offset": [0.1, 0.2], "rotation": 0.4, "scale": [1.5, 0.75]}}}}})",
                                    R"(, "images": [{"uri": "quadrants.png"}], "textures": [{"source": 0}])", ""}));
  const RenderedFrame img = render(
      model, R"({"model": {"uri": "m"}, "camera": {"position": [0, 0, 2], "target": [0, 0, 0], "projection": "orthographic", "ymag": 0.9},
    "output": {"width": 128, "height": 128, "format": "exr", "antialias": "none", "aovs": ["albedo", "position"]}})");
  const auto &albedo = layer(img, Aov::Albedo), &position = layer(img, Aov::Position);
  auto srgbDecode = [](double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); };
  size_t checked = 0, wrong = 0;
  for (size_t p = 0; p < size_t(img.width) * img.height; ++p) {
    if (img.rgba[p * 4 + 3] != 1.0f) continue;
    const double u = (position[p * 4] + 1) / 2, v = (1 - position[p * 4 + 1]) / 2;
    // glTF: uv' = T * R * S * uv, R = [cos sin; -sin cos].
    const double su = sx * u, sv = sy * v;
    const double ru = std::cos(rotation) * su + std::sin(rotation) * sv, rv = -std::sin(rotation) * su + std::cos(rotation) * sv;
    const double tu = ru + ox, tv = rv + oy;
    const double fu = tu - std::floor(tu), fv = tv - std::floor(tv);
    auto edge = [](double f) { return std::min({std::abs(f - 0.5), f, 1 - f}) * kMap; };
    if (edge(fu) < 2 || edge(fv) < 2) continue;  // bilinear filtering blends next to a quadrant's edge
    ++checked;
    const double expected = srgbDecode(std::round(kQuadrant[(fu >= 0.5) + 2 * (fv >= 0.5)] * 255) / 255);
    if (std::abs(albedo[p * 4] - expected) > 2e-3) ++wrong;
  }
  EXPECT_GT(checked, 5000u);
  EXPECT_EQ(wrong, 0u) << "of " << checked;
}

TEST_F(MaterialInputs, AGltfCameraRendersAsTheExplicitCameraItDescribes) {
  // Node 1: the camera at (0.3, 0.2, 3), turned 0.1 rad about y (quaternion [0, sin .05, 0, cos .05]).
  auto model = load(writeQuad(dir, {R"({"pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.5, 0.3, 1]}})", "",
                                    R"({"camera": 0, "translation": [0.3, 0.2, 3], "rotation": [0, 0.04997916927, 0, 0.99875026039]})"}));
  const std::string output = R"("output": {"width": 96, "height": 64, "format": "exr", "antialias": "none"})";
  const RenderedFrame fromGltf = render(model, R"({"model": {"uri": "m"}, "camera": {"gltfCamera": 0}, )" + output + "}");
  // Looking down -z rotated by 0.1 rad about y: forward (-sin .1, 0, -cos .1).
  std::ostringstream camera;
  camera.precision(17);
  camera << R"({"position": [0.3, 0.2, 3], "target": [)" << 0.3 - std::sin(0.1) << ", 0.2, " << 3 - std::cos(0.1) << R"(], "yfov": )"
         << 0.7 * 180 / std::numbers::pi << R"(, "near": 0.1})";
  const RenderedFrame explicitCamera = render(model, R"({"model": {"uri": "m"}, "camera": )" + camera.str() + ", " + output + "}");
  ASSERT_EQ(fromGltf.rgba.size(), explicitCamera.rgba.size());
  size_t covered = 0;
  double worst = 0;
  for (size_t i = 0; i < fromGltf.rgba.size(); ++i) {
    worst = std::max(worst, double(std::abs(fromGltf.rgba[i] - explicitCamera.rgba[i])));
    covered += i % 4 == 3 && fromGltf.rgba[i] == 1.0f;
  }
  EXPECT_GT(covered, 1000u);
  EXPECT_LT(worst, 1e-4);
}

TEST_F(MaterialInputs, VolumeThicknessIsBeerLambert) {
  auto model = load(writeQuad(dir, {R"({"extensions": {"KHR_materials_volume": {"thicknessFactor": 0.5, "attenuationDistance": 2,
      "attenuationColor": [0.5, 0.25, 1.0]}}})",
                                    "", ""}));
  const RenderedFrame img = render(model, R"({"model": {"uri": "m"}, "camera": {"position": [0, 0, 2], "target": [0, 0, 0]},
    "output": {"width": 32, "height": 32, "format": "exr", "antialias": "none", "aovs": ["thickness"]}})");
  const auto& t = layer(img, Aov::Thickness);
  const size_t centre = (16 * 32 + 16) * 4;
  ASSERT_EQ(img.rgba[centre + 3], 1.0f);
  const double expected[3] = {std::pow(0.5, 0.25), std::pow(0.25, 0.25), 1.0};
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(t[centre + c], expected[c], 1e-3) << c;
}

TEST_F(MaterialInputs, VertexColoursReachTheAlbedoOnlyWhereThePrimitiveHasThem) {
  // The G-buffer pipeline leaves out the colour varying for primitives without COLOR_0.
  for (bool hasColor : {true, false}) {
    auto model = std::make_shared<Model>(*sphereModel({0, 0, 0}, 1.0, 24));
    for (Vertex& v : model->vertices) v.color = glm::vec4(0.2f, 0.5f, 0.8f, 1.0f);
    model->primitives[0].hasColor = hasColor;
    const RenderedFrame img = render(model, R"({"model": {"uri": "m"}, "materials": [{"match": "*", "baseColorFactor": [0.5, 1, 1, 1]}],
      "output": {"width": 32, "height": 32, "format": "exr", "antialias": "none", "aovs": ["albedo"]}})");
    const size_t centre = (16 * 32 + 16) * 4;
    ASSERT_EQ(img.rgba[centre + 3], 1.0f);
    const glm::vec3 expected = hasColor ? glm::vec3(0.1f, 0.5f, 0.8f) : glm::vec3(0.5f, 1.0f, 1.0f);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(layer(img, Aov::Albedo)[centre + c], expected[c], 2e-3) << hasColor << " " << c;
  }
}

}  // namespace
}  // namespace lucent::test

namespace lucent::test {
namespace {

// KHR_materials_unlit (shading.md U1): the base colour, lit by nothing, in the emission term.
TEST_F(MaterialInputs, AnUnlitMaterialIsItsBaseColour) {
  auto model = load(writeQuad(dir, {R"({"pbrMetallicRoughness": {"baseColorFactor": [0.6, 0.3, 0.1, 1]},
      "extensions": {"KHR_materials_unlit": {}}})",
                                    R"(, "extensionsRequired": ["KHR_materials_unlit"])", ""}));
  const RenderedFrame img = render(model, R"({"model": {"uri": "m"}, "camera": {"position": [0, 0, 2], "target": [0, 0, 0]},
    "output": {"width": 32, "height": 32, "format": "exr", "antialias": "none", "aovs": ["emission", "direct"]}})");
  const size_t centre = (16 * 32 + 16) * 4;
  ASSERT_EQ(img.rgba[centre + 3], 1.0f);
  const float base[3] = {0.6f, 0.3f, 0.1f};
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(img.rgba[centre + c], base[c], 0.5 / 255 + 1e-6) << c << ": the base colour, as the 8-bit G-buffer holds it";
    EXPECT_EQ(layer(img, Aov::Emission)[centre + c], img.rgba[centre + c]) << c;
    EXPECT_EQ(layer(img, Aov::Direct)[centre + c], 0.0f) << c;
  }
}

// The Khronos conversion at two ends: a dielectric keeps its diffuse colour as base colour, and
// a black-diffuse coloured specular is a metal of that colour.
TEST(SpecularGlossiness, TheConversionKeepsADielectricsDiffuseAndMakesASpecularColourAMetal) {
  const MetallicRoughness dielectric = toMetallicRoughness({{0.5f, 0.25f, 0.1f, 0.8f}, glm::vec3(0.04f), 0.7f});
  EXPECT_EQ(dielectric.metallic, 0.0f);
  EXPECT_NEAR(dielectric.roughness, 0.3f, 1e-6);
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(dielectric.baseColor[c], glm::vec4(0.5f, 0.25f, 0.1f, 0.8f)[c], 1e-6) << c;
  const MetallicRoughness metal = toMetallicRoughness({{0, 0, 0, 1}, {0.9f, 0.6f, 0.3f}, 1.0f});
  EXPECT_NEAR(metal.metallic, 1.0f, 1e-4);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(metal.baseColor[c], glm::vec3(0.9f, 0.6f, 0.3f)[c], 1e-3) << c;
}

TEST(SpecularGlossiness, TexturesAreConvertedTexelByTexelAtTheDiffuseTexturesSize) {
  const DecodedImage diffuse{2, 1, {255, 128, 0, 255, 0, 0, 0, 255}};
  const DecodedImage specular{1, 1, {60, 60, 60, 204}};  // sRGB 60 is about linear 0.045; glossiness 0.8
  const ConvertedTextures t = toMetallicRoughnessTextures(&diffuse, &specular, {{1, 1, 1, 1}, glm::vec3(1), 1.0f});
  ASSERT_EQ(t.baseColor.width, 2);
  ASSERT_EQ(t.metallicRoughness.width, 2);
  EXPECT_EQ(t.metallicRoughness.rgba[1], 51) << "roughness 1 - 0.8 in G";
  EXPECT_EQ(t.baseColor.rgba[3], 255);
  const auto linear = [](uint8_t code) {
    const float c = code / 255.0f;
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
  };
  const MetallicRoughness first = toMetallicRoughness({{linear(255), linear(128), linear(0), 1}, glm::vec3(linear(60)), 0.8f});
  EXPECT_EQ(t.metallicRoughness.rgba[2], uint8_t(std::lround(first.metallic * 255))) << "metallic in B";
}

// A model that requires the extension renders, its textures converted.
TEST_F(MaterialInputs, ASpecularGlossinessMaterialRendersAsItsConversion) {
  const auto png = [&](const std::string& name, std::vector<float> rgba) {
    std::ofstream(dir / name, std::ios::binary) << std::string([&] {
      const std::vector<uint8_t> b = encodePng({rgba.data(), 1, 1, 4, 8, false});
      return std::string(b.begin(), b.end());
    }());
  };
  png("diffuse.png", {0.8f, 0.4f, 0.2f, 1});
  png("specgloss.png", {0.2f, 0.2f, 0.2f, 0.5f});
  auto model = load(writeQuad(dir, {R"({"extensions": {"KHR_materials_pbrSpecularGlossiness": {"diffuseTexture": {"index": 0},
      "specularGlossinessTexture": {"index": 1}}}})",
                                    R"(, "extensionsRequired": ["KHR_materials_pbrSpecularGlossiness"],
      "images": [{"uri": "diffuse.png"}, {"uri": "specgloss.png"}], "textures": [{"source": 0}, {"source": 1}])",
                                    ""}));
  const RenderedFrame img = render(model, R"({"model": {"uri": "m"}, "camera": {"position": [0, 0, 2], "target": [0, 0, 0]},
    "output": {"width": 16, "height": 16, "format": "exr", "antialias": "none", "aovs": ["albedo"]}})");
  const size_t centre = (8 * 16 + 8) * 4;
  ASSERT_EQ(img.rgba[centre + 3], 1.0f);
  const MetallicRoughness expected = toMetallicRoughness({{0.6038f, 0.1329f, 0.0331f, 1}, glm::vec3(0.0331f), 0.5f});
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(layer(img, Aov::Albedo)[centre + c], expected.baseColor[c], 0.02) << c;
}

}  // namespace
}  // namespace lucent::test

namespace lucent::test {
namespace {

// Quads like writeQuad's, one a material, the i-th at z = zs[i] (the camera looks down -z from
// z = 2, so a larger z is nearer).
std::string writeQuads(const fs::path& dir, const std::vector<std::string>& materials, const std::vector<double>& zs,
                       const std::string& topLevel = "") {
  writeQuad(dir, {materials[0], "", ""});  // quad.bin
  std::string meshes, nodes, roots;
  for (size_t i = 0; i < materials.size(); ++i) {
    const std::string sep = i ? ", " : "";
    meshes += sep + R"({"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2}, "indices": 3, "material": )" +
              std::to_string(i) + "}]}";
    nodes += sep + R"({"mesh": )" + std::to_string(i) + R"(, "translation": [0, 0, )" + std::to_string(zs[i]) + "]}";
    roots += sep + std::to_string(i);
  }
  std::string all;
  for (size_t i = 0; i < materials.size(); ++i) all += (i ? ", " : "") + materials[i];
  std::ofstream(dir / "quads.gltf") << R"({"asset": {"version": "2.0"}, )" << kQuadAccessors << R"(
    "meshes": [)" << meshes << R"(], "materials": [)"
                                    << all << R"(], "nodes": [)" << nodes << R"(], "scenes": [{"nodes": [)" << roots << "]}]" << topLevel
                                    << "}";
  return (dir / "quads.gltf").string();
}

// Emission only, lit by nothing: what reaches a pixel is (B1)'s blend of the emissions alone.
const char* kUnlitScene = R"({"model": {"uri": "m"}, "camera": {"position": [0, 0, 2], "target": [0, 0, 0], "yfov": 30},
    "lights": [], "ambient": {"intensity": 0}, "environment": null,
    "output": {"width": 16, "height": 16, "format": "exr", "antialias": "none"}})";

std::string emitter(const std::string& emissive, const std::string& more = "") {
  return R"({"pbrMetallicRoughness": {"baseColorFactor": [0, 0, 0, 1], "metallicFactor": 0}, "emissiveFactor": )" + emissive + more + "}";
}

glm::dvec3 centrePixel(const RenderedImage& img) {
  const size_t c = (8 * 16 + 8) * 4;
  return {img.rgba[c], img.rgba[c + 1], img.rgba[c + 2]};
}

void expectNearRelative(const glm::dvec3& got, const glm::dvec3& expected, const char* what) {
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c] / expected[c], 1.0, 1e-3) << what << ", channel " << c;
}

TEST_F(MaterialInputs, BlendedSurfacesAreBlendedBackToFrontOverTheOpaqueOnes) {
  const glm::dvec3 back(0.2, 0.4, 0.8), far(0.1, 0.9, 0.3), near(1.0, 0.5, 0.25);
  // Listed near first, so that only the sort puts them back to front.
  auto model = load(writeQuads(
      dir,
      {R"({"pbrMetallicRoughness": {"baseColorFactor": [0, 0, 0, 0.25], "metallicFactor": 0}, "emissiveFactor": [1.0, 0.5, 0.25], "alphaMode": "BLEND"})",
       R"({"pbrMetallicRoughness": {"baseColorFactor": [0, 0, 0, 0.5], "metallicFactor": 0}, "emissiveFactor": [0.1, 0.9, 0.3], "alphaMode": "BLEND"})",
       emitter("[0.2, 0.4, 0.8]")},
      {0.5, 0.25, 0.0}));
  const RenderedFrame img = render(model, kUnlitScene);
  // (B1): destination = a x emission + (1 - a) x destination, farthest first.
  const glm::dvec3 expected = 0.25 * near + 0.75 * (0.5 * far + 0.5 * back);
  expectNearRelative(centrePixel(img), expected, "two blended quads over an opaque one");
  EXPECT_EQ(img.rgba[(8 * 16 + 8) * 4 + 3], 1.0f);
}

TEST_F(MaterialInputs, AThinTransmissiveSurfacePassesItsBaseColourOfWhatIsBehind) {
  auto model =
      load(writeQuads(dir,
                      {R"({"pbrMetallicRoughness": {"baseColorFactor": [1, 0.5, 0.25, 1], "metallicFactor": 0, "roughnessFactor": 1},
                                    "extensions": {"KHR_materials_transmission": {"transmissionFactor": 1}}})",
                       emitter("[0.2, 0.4, 0.8]")},
                      {0.5, 0.0}, R"(, "extensionsUsed": ["KHR_materials_transmission"])"));
  const RenderedFrame img = render(model, kUnlitScene);
  // (B3) at normal incidence: T x baseColor x (1 - f0) of what is behind, f0 = 0.04.
  expectNearRelative(centrePixel(img), glm::dvec3(1, 0.5, 0.25) * 0.96 * glm::dvec3(0.2, 0.4, 0.8), "glass over an emitter");
  // With a volume, its Beer-Lambert factor: attenuationColor ^ (thickness / attenuationDistance) = (0.25, 1, 1) ^ 0.5.
  auto tinted =
      load(writeQuads(dir,
                      {R"({"pbrMetallicRoughness": {"baseColorFactor": [1, 0.5, 0.25, 1], "metallicFactor": 0, "roughnessFactor": 1},
                                     "extensions": {"KHR_materials_transmission": {"transmissionFactor": 1},
                                                    "KHR_materials_volume": {"thicknessFactor": 1, "attenuationDistance": 2, "attenuationColor": [0.25, 1, 1]}}})",
                       emitter("[0.2, 0.4, 0.8]")},
                      {0.5, 0.0}));
  expectNearRelative(centrePixel(render(tinted, kUnlitScene)), glm::dvec3(0.5, 0.5, 0.25) * 0.96 * glm::dvec3(0.2, 0.4, 0.8),
                     "glass with a volume over an emitter");
  // Alpha blends only under BLEND: an OPAQUE glass of alpha 0.5 is the same glass.
  auto opaque =
      load(writeQuads(dir,
                      {R"({"pbrMetallicRoughness": {"baseColorFactor": [1, 0.5, 0.25, 0.5], "metallicFactor": 0, "roughnessFactor": 1},
                                     "extensions": {"KHR_materials_transmission": {"transmissionFactor": 1}}})",
                       emitter("[0.2, 0.4, 0.8]")},
                      {0.5, 0.0}));
  expectNearRelative(centrePixel(render(opaque, kUnlitScene)), glm::dvec3(1, 0.5, 0.25) * 0.96 * glm::dvec3(0.2, 0.4, 0.8),
                     "OPAQUE glass ignores its alpha");
  // KHR_materials_ior (F1): a diamond's index reflects f0 = (1.42 / 3.42)^2 and passes the rest.
  auto diamond =
      load(writeQuads(dir,
                      {R"({"pbrMetallicRoughness": {"baseColorFactor": [1, 0.5, 0.25, 1], "metallicFactor": 0, "roughnessFactor": 1},
                                     "extensions": {"KHR_materials_transmission": {"transmissionFactor": 1}, "KHR_materials_ior": {"ior": 2.42}}})",
                       emitter("[0.2, 0.4, 0.8]")},
                      {0.5, 0.0}));
  const double f0 = std::pow(1.42 / 3.42, 2);
  expectNearRelative(centrePixel(render(diamond, kUnlitScene)), glm::dvec3(1, 0.5, 0.25) * (1 - f0) * glm::dvec3(0.2, 0.4, 0.8),
                     "diamond over an emitter");
}

// KHR_materials_variants: each primitive draws the material the scene's variant maps it to.
// Two quads share material 0 but map it differently (the loader gives the second a copy), so
// that a variant paints them apart; an override matches the material drawn; a variant that
// draws an opaque quad with a BLEND material blends it; an unknown variant is refused with the
// model's.
TEST_F(MaterialInputs, AVariantDrawsTheMaterialEachPrimitiveMapsItTo) {
  writeQuad(dir, {emitter("[1, 0, 0]"), "", ""});  // quad.bin
  auto primitive = [](const std::string& mappings) {
    return R"({"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2}, "indices": 3, "material": 0,
               "extensions": {"KHR_materials_variants": {"mappings": )" +
           mappings + "}}}]}";
  };
  const std::string glass =
      R"({"pbrMetallicRoughness": {"baseColorFactor": [0, 0, 0, 0.5], "metallicFactor": 0}, "emissiveFactor": [0, 0, 1], "alphaMode": "BLEND"})";
  std::ofstream(dir / "variants.gltf")
      << R"({"asset": {"version": "2.0"}, "extensionsUsed": ["KHR_materials_variants"],
    "extensions": {"KHR_materials_variants": {"variants": [{"name": "a"}, {"name": "b"}, {"name": "glass"}]}}, )"
      << kQuadAccessors << R"("meshes": [)"
      << primitive(R"([{"material": 1, "variants": [0]}, {"material": 2, "variants": [1]}, {"material": 3, "variants": [2]}])") << ", "
      << primitive(R"([{"material": 2, "variants": [0]}])") << R"(], "materials": [)" << emitter("[1, 0, 0]") << ", "
      << emitter("[0, 1, 0]", R"(, "name": "green")") << ", " << emitter("[0, 0, 1]") << ", " << glass << R"(],
    "nodes": [{"mesh": 0, "translation": [-1.5, 0, 0]}, {"mesh": 1, "translation": [1.5, 0, 0]}], "scenes": [{"nodes": [0, 1]}]})";
  auto model = load((dir / "variants.gltf").string());
  EXPECT_EQ(model->variants, (std::vector<std::string>{"a", "b", "glass"}));
  auto scene = [](const std::string& model, const std::string& materials = "[]") {
    return R"({"model": {"uri": "m")" + model +
           R"(}, "camera": {"position": [0, 0, 2], "target": [0, 0, 0], "projection": "orthographic", "ymag": 1.5},
      "lights": [], "ambient": {"intensity": 0}, "environment": null, "materials": )" +
           materials + R"(, "output": {"width": 32, "height": 16, "format": "exr", "antialias": "none"}})";
  };
  auto sides = [&](const std::string& json) {
    const RenderedFrame img = render(model, json);
    auto at = [&](int x) { return glm::dvec3(img.rgba[(8 * 32 + x) * 4], img.rgba[(8 * 32 + x) * 4 + 1], img.rgba[(8 * 32 + x) * 4 + 2]); };
    return std::make_pair(at(8), at(24));
  };
  const glm::dvec3 red(1, 0, 0), green(0, 1, 0), blue(0, 0, 1);
  EXPECT_EQ(sides(scene("")), std::make_pair(red, red)) << "the default materials";
  EXPECT_EQ(sides(scene(R"(, "variant": "a")")), std::make_pair(green, blue));
  EXPECT_EQ(sides(scene(R"(, "variant": "b")")), std::make_pair(blue, red)) << "b maps the right quad to none: its own";
  EXPECT_EQ(sides(scene(R"(, "variant": "a")", R"([{"match": {"name": "green"}, "emissiveFactor": [0.5, 0.5, 0]}])")),
            std::make_pair(glm::dvec3(0.5, 0.5, 0), blue))
      << "an override matches the material drawn";
  // (B1) at alpha 0.5 over a transparent background: its straight colour, half covering.
  EXPECT_EQ(sides(scene(R"(, "variant": "glass")")), std::make_pair(blue, red));
  EXPECT_EQ(render(model, scene(R"(, "variant": "glass")")).rgba[(8 * 32 + 8) * 4 + 3], 0.5f) << "the glass variant blends";
  try {
    render(model, scene(R"(, "variant": "c")"));
    ADD_FAILURE() << "an unknown variant was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/model/variant: no variant is named 'c' (the model's variants: 'a', 'b', 'glass')"),
              std::string::npos)
        << e.what();
  }
}

// KHR_materials_specular's textures are its factors texel by texel (F1): specularTexture's alpha
// (linear) and specularColorTexture's colour (sRGB), here one image read both ways, give the
// image the same factors give; and that image is not the core dielectric's.
TEST_F(MaterialInputs, SpecularTexturesAreReadAsTheirFactors) {
  const std::vector<float> texel = {1.0f, 128 / 255.0f, 0.0f, 51 / 255.0f};
  const std::vector<uint8_t> png = encodePng({texel.data(), 1, 1, 4, 8, false});
  std::ofstream(dir / "specular.png", std::ios::binary).write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
  const std::string images = R"(, "images": [{"uri": "specular.png"}], "textures": [{"source": 0}])";
  auto quad = [&](const std::string& specular) {
    return load(
        writeQuad(dir, {R"({"pbrMetallicRoughness": {"baseColorFactor": [0.1, 0.1, 0.1, 1], "metallicFactor": 0, "roughnessFactor": 0.35},
                  "extensions": {"KHR_materials_specular": )" +
                            specular + "}}",
                        images, ""}));
  };
  const char* scene = R"({"model": {"uri": "m"}, "camera": {"position": [0, 0, 2], "target": [0, 0, 0], "yfov": 50},
    "lights": [{"type": "point", "position": [0.3, 0.2, 1.5], "intensity": 4}], "environment": {"intensity": 0.5},
    "output": {"width": 48, "height": 48, "format": "exr", "antialias": "none"}})";
  const double srgb128 = std::pow((128 / 255.0 + 0.055) / 1.055, 2.4);
  const RenderedFrame textured = render(quad(R"({"specularTexture": {"index": 0}, "specularColorTexture": {"index": 0}})"), scene);
  const RenderedFrame factors =
      render(quad(R"({"specularFactor": 0.2, "specularColorFactor": [1, )" + std::to_string(srgb128) + ", 0]}"), scene);
  const RenderedFrame core = render(quad("{}"), scene);
  double worst = 0, fromCore = 0;
  for (size_t i = 0; i < textured.rgba.size(); ++i) {
    if (i % 4 == 3 || textured.rgba[i - i % 4 + 3] != 1.0f) continue;
    worst = std::max(worst, std::abs(textured.rgba[i] - factors.rgba[i]) / std::max(double(factors.rgba[i]), 1e-3));
    fromCore = std::max(fromCore, std::abs(double(core.rgba[i]) - factors.rgba[i]) / std::max(double(factors.rgba[i]), 1e-3));
  }
  EXPECT_LT(worst, 1e-3);
  EXPECT_GT(fromCore, 0.3);
}

TEST_F(MaterialInputs, ABlendedSurfaceOverTheBackgroundCoversItByItsAlpha) {
  auto model = load(writeQuads(dir, {emitter("[1.0, 0.5, 0.25]", R"(, "alphaMode": "BLEND")")}, {0.0}));
  // baseColorFactor alpha 1 in emitter(): set 0.25 through the scene's override.
  const std::string scene = std::string(kUnlitScene)
                                .replace(std::string(kUnlitScene).find(R"("output")"), 0,
                                         R"("materials": [{"match": "*", "baseColorFactor": [0, 0, 0, 0.25]}], )");
  const RenderedFrame img = render(model, scene);
  const size_t c = (8 * 16 + 8) * 4;
  EXPECT_NEAR(img.rgba[c + 3], 0.25f, 1e-6) << "coverage: the background shows through three quarters";
  expectNearRelative(centrePixel(img), glm::dvec3(1.0, 0.5, 0.25), "straight colour over a transparent background");
}

// A BLEND surface whose alpha is 1 everywhere is opaque: the G-buffer draws it (its AOVs hold
// it); one of alpha 0.5 is the forward pass's (beauty only).
TEST_F(MaterialInputs, ABlendSurfaceOfAlphaOneIsDrawnAsOpaque) {
  auto model = load(writeQuads(dir, {emitter("[0.3, 0.3, 0.3]", R"(, "alphaMode": "BLEND")")}, {0.0}));
  std::string scene = std::string(kUnlitScene);
  scene.replace(scene.find(R"("antialias": "none")"), 0, R"("aovs": ["emission"], )");
  const size_t c = (8 * 16 + 8) * 4;
  EXPECT_NEAR(layer(render(model, scene), Aov::Emission)[c], 0.3f, 1e-3) << "alpha 1: in the G-buffer";
  std::string halfAlpha = scene;
  halfAlpha.replace(halfAlpha.find(R"("output")"), 0, R"("materials": [{"match": "*", "baseColorFactor": [0, 0, 0, 0.5]}], )");
  const RenderedFrame blended = render(model, halfAlpha);
  EXPECT_EQ(layer(blended, Aov::Emission)[c], 0.0f) << "alpha 0.5: blended, not in the G-buffer";
  EXPECT_NEAR(blended.rgba[c], 0.3f, 1e-3) << "straight colour";
  EXPECT_NEAR(blended.rgba[c + 3], 0.5f, 1e-6) << "over the transparent background";
}

// KHR_materials_anisotropy (shading.md N0-N2): the highlight of a point light near the camera
// stretches along the anisotropy's direction. The quad has no TANGENT, so its tangent frame is
// the derivative frame of its UV: t along +x (u), b along -y (v); a rotation of 90 degrees
// turns the direction to b.
struct HighlightSpread {
  double x = 0, y = 0;  // the standard deviations of the highlight's luminance across the image
  double xy = 0;        // its covariance (image y down): < 0 along up-right, > 0 along up-left
};

HighlightSpread highlightSpread(const RenderedImage& img) {
  double peak = 0;
  for (size_t p = 0; p < size_t(img.width) * img.height; ++p) peak = std::max(peak, double(img.rgba[p * 4 + 1]));
  double w = 0, mx = 0, my = 0, mxx = 0, myy = 0, mxy = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const double g = img.rgba[(size_t(y) * img.width + x) * 4 + 1];
      if (g < 0.25 * peak) continue;  // the highlight, not the diffuse floor
      w += g, mx += g * x, my += g * y, mxx += g * x * x, myy += g * y * y, mxy += g * x * y;
    }
  mx /= w, my /= w;
  return {std::sqrt(mxx / w - mx * mx), std::sqrt(myy / w - my * my), mxy / w - mx * my};
}

// The quad seen from (0, 0, z), lit by a point light on the way, 3/4 of the distance out, with
// nothing else; `overrides`: the fields of a material override for every material, or none.
std::string pointLitFrom(double z, const std::string& overrides = "") {
  return R"({"model": {"uri": "m"}, "camera": {"position": [0, 0, )" + std::to_string(z) +
         R"(], "target": [0, 0, 0], "yfov": 60}, "lights": [{"type": "point", "position": [0, 0, )" + std::to_string(0.75 * z) +
         R"(], "intensity": 4}], "environment": null, "ambient": {"intensity": 0}, )" +
         (overrides.empty() ? "" : R"("materials": [{"match": "*", )" + overrides + "}], ") +
         R"("output": {"width": 96, "height": 96, "format": "exr", "antialias": "none"}})";
}

TEST_F(MaterialInputs, AnisotropyStretchesTheHighlightAlongItsDirection) {
  auto quad = load(writeQuad(dir, {R"({"pbrMetallicRoughness": {"baseColorFactor": [0.05, 0.05, 0.05, 1], "metallicFactor": 0.8,
                                       "roughnessFactor": 0.25}})",
                                   "", ""}));
  auto spread = [&](const std::string& anisotropy) { return highlightSpread(render(quad, pointLitFrom(2, anisotropy))); };
  const HighlightSpread round = spread(R"("anisotropyStrength": 0)"), along = spread(R"("anisotropyStrength": 0.9)"),
                        turned = spread(R"("anisotropyStrength": 0.9, "anisotropyRotation": 1.5707963)");
  EXPECT_NEAR(round.x / round.y, 1.0, 0.05);
  EXPECT_GT(along.x / along.y, 2.0) << along.x << " x " << along.y;
  EXPECT_GT(turned.y / turned.x, 2.0) << turned.x << " x " << turned.y;
}

// The direction turns counter-clockwise from the tangent towards b = (n x t) w (N0), the same
// through the mesh's TANGENT as through the UV's derivative frame, and on a double-sided back
// face, seen from behind, as a mirror shows it. The quad's u runs along +x and v down, so
// glTF's frame is t = +x, b = +y: 45 degrees is up-right seen from the front.
TEST_F(MaterialInputs, AnisotropyTurnsCounterClockwiseFromTheTangentWithOrWithoutTangents) {
  const std::string brushed = R"({"pbrMetallicRoughness": {"baseColorFactor": [0.05, 0.05, 0.05, 1], "metallicFactor": 0.8,
    "roughnessFactor": 0.25}, "doubleSided": true, "extensions": {"KHR_materials_anisotropy": {"anisotropyStrength": 0.9,
    "anisotropyRotation": 0.7853982}}})";
  for (const bool tangents : {true, false}) {
    auto quad = load(writeQuad(dir, {brushed, "", "", tangents}));
    auto covariance = [&](double z) { return highlightSpread(render(quad, pointLitFrom(z))).xy; };
    EXPECT_LT(covariance(2), -1.0) << "front, tangents " << tangents;
    EXPECT_GT(covariance(-2), 1.0) << "back, tangents " << tangents;
  }
}

// A primitive without TANGENT gets glTF's frame at every vertex (vertexTangents): along dp/du,
// its w making (n x t) w point up the texture; the quad's u runs along +x and v down.
TEST_F(MaterialInputs, APrimitiveWithoutTangentsGetsGltfsFrameAtEveryVertex) {
  auto quad = load(writeQuad(dir, {R"({"pbrMetallicRoughness": {}})", "", ""}));
  ASSERT_EQ(quad->primitives.size(), 1u);
  EXPECT_TRUE(quad->primitives[0].hasTangents);
  for (const Vertex& v : quad->vertices) {
    EXPECT_NEAR(v.tangent.x, 1.0f, 1e-6f);
    EXPECT_NEAR(std::abs(v.tangent.y) + std::abs(v.tangent.z), 0.0f, 1e-6f);
    EXPECT_EQ(v.tangent.w, 1.0f);
  }
}

// A normal map's +x is right in its image and +y up (glTF: increasing u, decreasing v), through
// the mesh's TANGENT and through the UV's derivative frame alike: a map tilted up and right is
// lit by a light there as the same map with tangents is, and brighter than by a light opposite.
TEST_F(MaterialInputs, ANormalMapReadsTheSameWithOrWithoutTangents) {
  const std::vector<float> tilted = {0.5f + 0.5f * 0.48f, 0.5f + 0.5f * 0.36f, 0.5f + 0.5f * 0.8f, 1.0f};  // (0.48, 0.36, 0.8)
  const std::vector<uint8_t> png = encodePng({tilted.data(), 1, 1, 4, 8, false});
  std::ofstream(dir / "normal.png", std::ios::binary).write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
  const std::string images = R"(, "images": [{"uri": "normal.png"}], "textures": [{"source": 0}])";
  const std::string mapped =
      R"({"pbrMetallicRoughness": {"baseColorFactor": [0.6, 0.6, 0.6, 1], "metallicFactor": 0, "roughnessFactor": 0.6},
    "normalTexture": {"index": 0}})";
  auto image = [&](bool tangents, double towards) {
    return render(load(writeQuad(dir, {mapped, images, "", tangents})),
                  R"({"model": {"uri": "m"}, "camera": {"position": [0, 0, 2], "target": [0, 0, 0], "yfov": 50},
      "lights": [{"type": "directional", "direction": [)" +
                      std::to_string(-towards) + ", " + std::to_string(-towards) +
                      R"(, -1], "intensity": 3}], "environment": null, "ambient": {"intensity": 0},
      "output": {"width": 16, "height": 16, "format": "exr", "antialias": "none"}})");
  };
  const RenderedFrame withTangents = image(true, 1), derived = image(false, 1), below = image(false, -1);
  double worst = 0;
  for (size_t i = 0; i < withTangents.rgba.size(); ++i)
    worst = std::max(worst, std::abs(double(withTangents.rgba[i]) - derived.rgba[i]) / std::max(double(withTangents.rgba[i]), 1e-3));
  EXPECT_LT(worst, 1e-3);
  EXPECT_GT(centrePixel(derived).g, 1.5 * centrePixel(below).g);
}

// A frame holds four G-buffer layers (lavapipe's eight colour attachments): one whose material
// needs all five (a specular layer from its index, a coat, a sheen, a film and anisotropy)
// leaves the anisotropy out and draws the rest, as the same material without it; with four
// (the core index: no specular layer) the anisotropy is drawn.
TEST_F(MaterialInputs, AFrameNeedingFiveLayersLeavesTheAnisotropyOut) {
  auto quad = load(writeQuad(dir, {R"({"pbrMetallicRoughness": {"baseColorFactor": [0.3, 0.2, 0.1, 1], "metallicFactor": 0.5,
                                       "roughnessFactor": 0.3}})",
                                   "", ""}));
  auto image = [&](double ior, double anisotropy) {
    return render(quad, R"({"model": {"uri": "m"}, "camera": {"position": [0.3, 0.2, 2], "target": [0, 0, 0], "yfov": 60},
      "lights": [{"type": "point", "position": [0.2, 0.4, 1.5], "intensity": 4}],
      "materials": [{"match": "*", "ior": )" +
                            std::to_string(ior) + R"(, "clearcoatFactor": 0.5, "clearcoatRoughnessFactor": 0.2,
        "sheenColorFactor": [0.3, 0.3, 0.5], "sheenRoughnessFactor": 0.4, "iridescenceFactor": 0.6,
        "anisotropyStrength": )" +
                            std::to_string(anisotropy) + R"(}],
      "output": {"width": 48, "height": 48, "format": "exr", "antialias": "none"}})");
  };
  auto largestDifference = [](const RenderedImage& a, const RenderedImage& b) {
    double d = 0;
    for (size_t i = 0; i < a.rgba.size(); ++i) d = std::max(d, double(std::abs(a.rgba[i] - b.rgba[i])));
    return d;
  };
  const RenderedFrame five = image(1.4, 0.9), four = image(1.5, 0.9);
  EXPECT_EQ(largestDifference(five, image(1.4, 0)), 0.0);
  EXPECT_GT(largestDifference(four, image(1.5, 0)), 0.01);
  ASSERT_EQ(five.warnings.lines.size(), 1u);
  EXPECT_NE(five.warnings.lines[0].find("KHR_materials_anisotropy is drawn isotropic on this frame's opaque surfaces"), std::string::npos);
  EXPECT_TRUE(four.warnings.lines.empty());
}

// One warning an ignored extension, naming the first four materials and counting the rest.
TEST_F(MaterialInputs, AnIgnoredExtensionOnManyMaterialsIsOneWarningNamingTheFirstFour) {
  std::vector<std::string> materials;
  for (int i = 0; i < 6; ++i)
    materials.push_back(R"({"name": "cloth)" + std::to_string(i) + R"(", "extensions": {"KHR_materials_dispersion": {"dispersion": 1}}})");
  Warnings w;
  loadModelFile(writeQuads(dir, materials, {0, 0.1, 0.2, 0.3, 0.4, 0.5}), w);
  size_t said = 0;
  for (const std::string& line : w.lines)
    if (line.find("KHR_materials_dispersion is not drawn; the materials 'cloth0' (0), 'cloth1' (1), 'cloth2' (2), 'cloth3' (3) and 2 more "
                  "are drawn without it") != std::string::npos)
      ++said;
  EXPECT_EQ(said, 1u);
}

}  // namespace
}  // namespace lucent::test
