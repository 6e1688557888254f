#include "scene/resolved_scene.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "model/drawn_positions.h"

namespace lucent {
namespace {

constexpr double kDegrees = std::numbers::pi / 180.0;

glm::dvec3 safeNormalize(glm::dvec3 v, glm::dvec3 fallback) {
  const double len = glm::length(v);
  return len > 0 && std::isfinite(len) ? v / len : fallback;
}

// near/far that enclose the bounding sphere as seen from `eye` along `forward`.
void fitDepthRange(Camera& c, const Bounds& b) {
  const double along = glm::dot(b.center - c.eye, c.forward);
  c.far = std::max(along + b.radius * 1.01, b.radius * 1e-3);
  c.near = std::max(along - b.radius * 1.01, c.far * 1e-5);
}

// What a framing holds, in world space: the model's drawn positions (DrawnPositions, as its
// bounds); for a turntable, the rims of its bounding cylinder about the vertical through
// the bounding sphere's centre, as two 32-gons about it, so that every azimuth frames alike.
// `visit` is called with each, as many times as the caller passes over them: nothing is kept.
class FramedPoints {
 public:
  FramedPoints(const Model& model, bool turntable) : model_(model), turntable_(turntable), drawn_(model) {
    if (turntable)
      drawn_.forEach([&](glm::dvec3 p) {
        radius_ = std::max(radius_, glm::length(glm::dvec2(p.x - model.bounds.center.x, p.z - model.bounds.center.z)));
      });
  }
  template <class Visit>
  void forEach(Visit visit) const {
    if (!turntable_) return drawn_.forEach(visit);
    constexpr int kSides = 32;
    const double circumscribed = radius_ / std::cos(std::numbers::pi / kSides);
    const glm::dvec3 c = model_.bounds.center;
    for (int k = 0; k < kSides; ++k)
      for (double y : {model_.bounds.min.y, model_.bounds.max.y})
        visit(glm::dvec3(c.x + circumscribed * std::cos(2 * std::numbers::pi * k / kSides), y,
                         c.z + circumscribed * std::sin(2 * std::numbers::pi * k / kSides)));
  }

 private:
  const Model& model_;
  bool turntable_;
  DrawnPositions drawn_;
  double radius_ = 0;
};

// Framing (scene.md camera.frame): from the azimuth and elevation, the camera looks at the
// centre of the model's extent across the view, from the distance at which every vertex lies
// inside the image less its padding on each side, in both of the image's directions (of a
// turntable, every point of the FramedPoints cylinder). With (x, y, z) a point about the
// look-at point (x right, y up, z towards the eye), a perspective view holds it where
// |x| <= tanX (d - z) and |y| <= tanY (d - z): d = max(z + max(|x| / tanX, |y| / tanY)).
Camera framingCamera(const FramingCamera& f, const Model& model, int width, int height) {
  const Bounds& b = model.bounds;
  Camera c;
  c.width = width;
  c.height = height;
  c.projection = f.projection;
  const double az = f.azimuth * kDegrees, el = f.elevation * kDegrees;
  const glm::dvec3 toEye(std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el));
  c.forward = -toEye;
  c.up =
      std::abs(f.elevation) > 89.999 ? glm::dvec3(-std::sin(az), 0, -std::cos(az)) * (f.elevation > 0 ? 1.0 : -1.0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 right = glm::normalize(glm::cross(c.forward, c.up)), up = glm::cross(right, c.forward);
  auto viewed = [&](glm::dvec3 p) {
    return glm::dvec3(glm::dot(p - b.center, right), glm::dot(p - b.center, up), glm::dot(p - b.center, toEye));
  };
  const FramedPoints points(model, f.turntable);
  glm::dvec2 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  points.forEach([&](glm::dvec3 world) {
    const glm::dvec2 p(viewed(world));
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  });
  const glm::dvec2 centre = lo.x <= hi.x ? (lo + hi) / 2.0 : glm::dvec2(0);
  const glm::dvec3 target = b.center + right * centre.x + up * centre.y;
  const double aspect = double(width) / height;
  const double fill = 1.0 - 2.0 * f.padding;  // the model spans at most this fraction of each side
  // A floor of a thousandth of the bounding radius on every extent: a point or a line still
  // frames, and the eye stays off the nearest vertex.
  const double floor = 1e-3 * b.radius;
  c.yfov = f.yfov * kDegrees;
  if (f.projection == Projection::Perspective) {
    const double tanY = fill * std::tan(c.yfov / 2), tanX = tanY * aspect;
    double distance = 0;
    points.forEach([&](glm::dvec3 world) {
      const glm::dvec3 p = viewed(world);
      const double x = std::max(std::abs(p.x - centre.x), floor), y = std::max(std::abs(p.y - centre.y), floor);
      distance = std::max(distance, p.z + std::max(x / tanX, y / tanY));
    });
    c.eye = target + toEye * distance;
  } else {
    double halfHeight = floor;
    points.forEach([&](glm::dvec3 world) {
      const glm::dvec3 p = viewed(world);
      halfHeight = std::max({halfHeight, std::abs(p.y - centre.y), std::abs(p.x - centre.x) / aspect});
    });
    c.ymag = halfHeight / fill;
    c.eye = target + toEye * (b.radius * 2.0);
  }
  fitDepthRange(c, b);
  return c;
}

Camera explicitCamera(const ExplicitCamera& e, const Model& model, int width, int height) {
  Camera c;
  c.width = width;
  c.height = height;
  c.eye = e.position;
  c.forward = glm::normalize(e.target - e.position);
  c.up = e.up;
  c.projection = e.projection;
  c.yfov = e.yfov * kDegrees;
  c.ymag = e.ymag;
  fitDepthRange(c, model.bounds);
  if (e.near) c.near = *e.near;
  if (e.far) c.far = *e.far;
  if (c.near >= c.far) c.far = c.near * 2;
  return c;
}

Camera modelCamera(const ModelCamera& m, const Model& model, int width, int height) {
  Camera c;
  c.width = width;
  c.height = height;
  c.eye = glm::dvec3(m.world[3]);
  c.forward = safeNormalize(glm::dvec3(m.world * glm::dvec4(0, 0, -1, 0)), {0, 0, -1});
  c.up = safeNormalize(glm::dvec3(m.world * glm::dvec4(0, 1, 0, 0)), {0, 1, 0});
  c.projection = m.perspective ? Projection::Perspective : Projection::Orthographic;
  c.yfov = m.yfov;
  c.ymag = m.ymag;
  fitDepthRange(c, model.bounds);
  if (m.znear > 0) c.near = m.znear;
  if (m.zfar && *m.zfar > c.near) c.far = *m.zfar;
  if (c.near >= c.far) c.far = c.near * 2;
  return c;
}

Light fromDescription(const LightDescription& d) {
  Light l;
  l.type = d.type;
  l.position = d.position;
  l.direction = safeNormalize(d.direction, {0, 0, -1});
  l.radiantColor = d.color * d.intensity;
  l.range = d.range;
  l.cosOuter = std::cos(d.outerConeAngle * kDegrees);
  l.cosInner = std::cos(d.innerConeAngle * kDegrees);
  l.translucencyScale = d.translucencyScale;
  l.castShadows = d.castShadows;
  return l;
}

Light fromPunctual(const PunctualLight& p) {
  Light l;
  l.type = p.type == PunctualLight::Type::Directional ? LightType::Directional
           : p.type == PunctualLight::Type::Spot      ? LightType::Spot
                                                      : LightType::Point;
  l.position = p.position;
  l.direction = safeNormalize(p.direction, {0, 0, -1});
  l.radiantColor = glm::max(p.color, 0.0) * std::max(p.intensity, 0.0);
  l.range = std::max(p.range, 0.0);
  l.cosOuter = std::cos(p.outerConeAngle);
  l.cosInner = std::cos(std::min(p.innerConeAngle, p.outerConeAngle - 1e-4));
  return l;
}

// Whether an override's match selects glTF material `index` (a loader's copy is its original).
bool matches(const MaterialMatch& match, const Model& model, int index) {
  const Material& m = model.materials[index];
  switch (match.kind) {
    case MaterialMatch::Kind::All: return true;
    case MaterialMatch::Kind::Name: return m.name == match.name;
    case MaterialMatch::Kind::Index: return match.index == (m.copyOf >= 0 ? m.copyOf : index);
  }
  return false;
}

// KHR_materials_variants: for each of the model's materials, the one it draws as under the
// scene's variant (model.variant), itself without one.
std::vector<int> variantSources(const Model& model, const std::optional<std::string>& variant) {
  std::vector<int> sources(model.materials.size());
  for (size_t i = 0; i < sources.size(); ++i) sources[i] = static_cast<int>(i);
  if (!variant) return sources;
  const auto it = std::find(model.variants.begin(), model.variants.end(), *variant);
  if (it == model.variants.end())
    throw InputError(
        "/model/variant",
        "no variant is named '" + *variant + "' (" +
            (model.variants.empty() ? "the model has no KHR_materials_variants" : "the model's variants: " + variantList(model)) + ")");
  const int v = static_cast<int>(it - model.variants.begin());
  for (size_t i = 0; i < sources.size(); ++i)
    for (const auto& [variant, material] : model.variantMaterials[i])
      if (variant == v) sources[i] = material;
  return sources;
}

// The thickness a material has of its own, when the scene names none.
void ownThickness(ResolvedTranslucency& r, const Material& m, const Primitive* anyPrimitive) {
  if (m.translucency && m.translucency->thicknessTexture) {
    r.thickness = ThicknessKind::Texture;
    r.texture = m.translucency->thicknessTexture;
  } else if (m.volume) {
    r.thickness = ThicknessKind::Volume;
    r.texture = m.volume->thicknessTexture;
  } else if (anyPrimitive && anyPrimitive->hasThickness) {
    r.thickness = ThicknessKind::Vertex;
  } else {
    r.thickness = ThicknessKind::Bake;
  }
}

// LUCENT_materials_translucency: its parameters, and the material's own thickness.
ResolvedTranslucency fromGltfTranslucency(const MaterialTranslucency& t, const Material& m, const Primitive* anyPrimitive) {
  ResolvedTranslucency r;
  r.power = t.power;
  r.distortion = t.distortion;
  r.ambient = t.ambient;
  r.scale = t.scale;
  r.tint = glm::dvec3(t.tint);
  ownThickness(r, m, anyPrimitive);
  return r;
}

ResolvedTranslucency fromSceneTranslucency(const Translucency& t, const Material& m, const Primitive* prim, const std::string& pointer) {
  ResolvedTranslucency r;
  r.power = t.power;
  r.distortion = t.distortion;
  r.ambient = t.ambient;
  r.scale = t.scale;
  r.tint = t.tint;
  r.wrap = t.wrap;
  r.diffuseScale = t.diffuseScale;
  r.pointer = pointer + "/translucency/thickness";
  if (!t.thickness) {
    ownThickness(r, m, prim);
  } else if (const auto* v = std::get_if<ThicknessValue>(&*t.thickness)) {
    r.thickness = ThicknessKind::Constant;
    r.constant = v->value;
  } else if (const auto* tex = std::get_if<ThicknessTexture>(&*t.thickness)) {
    r.thickness = ThicknessKind::Texture;
    r.sceneTextureUri = tex->uri;
    r.texture.texCoord = tex->texCoord;
  } else {
    r.thickness = ThicknessKind::Bake;
    r.bake = std::get<ThicknessBake>(*t.thickness).settings;
  }
  return r;
}

}  // namespace

glm::dmat4 Camera::view() const { return glm::lookAtRH(eye, eye + forward, up); }

glm::dmat4 Camera::projectionMatrix() const {
  const double aspect = double(width) / height;
  // Reversed Z: passing (far, near) maps near to depth 1 and far to 0, which spreads float
  // depth precision evenly. The viewport's negative height keeps glTF's y-up convention.
  if (projection == Projection::Perspective) return glm::perspectiveRH_ZO(yfov, aspect, far, near);
  return glm::orthoRH_ZO(-ymag * aspect, ymag * aspect, -ymag, ymag, far, near);
}

bool ResolvedScene::anyTranslucent() const {
  for (const ResolvedMaterial& m : materials)
    if (m.translucency) return true;
  return false;
}

std::vector<Light> defaultRig(const Camera& camera, const Bounds&, bool environmentLit) {
  const glm::dvec3 f = camera.forward;
  const glm::dvec3 right = safeNormalize(glm::cross(f, camera.up), {1, 0, 0});
  const glm::dvec3 up = glm::cross(right, f);
  auto directional = [](glm::dvec3 travel, double intensity, double translucencyScale) {
    Light l;
    l.type = LightType::Directional;
    l.direction = glm::normalize(travel);
    l.radiantColor = glm::dvec3(intensity);
    l.translucencyScale = translucencyScale;
    return l;
  };
  std::vector<Light> rig = {
      // Key: from the camera's upper left, slightly in front.
      directional(f * 0.6 + right * 0.6 - up * 0.55, 2.5, 1.0),
      // Back: from behind the model towards the camera and a little down, so light shines through.
      directional(-f - up * 0.25, 3.0, 1.0),
  };
  // The back light lights the side the camera does not see: its shadows would fall there too,
  // and cost a shadow map (shading.md S1) a frame for a rim.
  rig[1].castShadows = false;
  // Fill: from the right at eye height, dim; an environment fills instead.
  if (!environmentLit) rig.push_back(directional(f * 0.5 - right * 0.85, 0.8, 1.0));
  return rig;
}

namespace {

Camera resolveCamera(const CameraDescription& camera, const Model& model, int w, int h) {
  if (const auto* frame = std::get_if<FramingCamera>(&camera)) return framingCamera(*frame, model, w, h);
  if (const auto* explicitCam = std::get_if<ExplicitCamera>(&camera)) return explicitCamera(*explicitCam, model, w, h);
  const int index = std::get<GltfCameraRef>(camera).index;
  if (index >= static_cast<int>(model.cameras.size()))
    throw InputError("/camera/gltfCamera", "camera " + std::to_string(index) + " does not exist; the model has " +
                                               std::to_string(model.cameras.size()) + " cameras");
  return modelCamera(model.cameras[index], model, w, h);
}

// The scene's lights, else the model's (the first kMaxLights), else the default rig.
std::vector<Light> resolveLights(const SceneDescription& scene, const Model& model, const Camera& camera, bool environmentLit) {
  std::vector<Light> lights;
  if (scene.lights) {
    for (const LightDescription& d : *scene.lights) lights.push_back(fromDescription(d));
  } else if (!model.lights.empty()) {
    for (const PunctualLight& p : model.lights) lights.push_back(fromPunctual(p));
    if (lights.size() > kMaxLights) lights.resize(kMaxLights);
  } else {
    lights = defaultRig(camera, model.bounds, environmentLit);
  }
  return lights;
}

// The glTF's materials, translucent where they carry LUCENT_materials_translucency or
// KHR_materials_volume; material i as glTF material sources[i] (variantSources). `primitiveOf`:
// a primitive of each material, to know its attributes.
std::vector<ResolvedMaterial> gltfMaterials(const Model& model, const std::vector<int>& sources,
                                            const std::vector<const Primitive*>& primitiveOf) {
  std::vector<ResolvedMaterial> materials;
  for (size_t i = 0; i < model.materials.size(); ++i) {
    const Material& m = model.materials[sources[i]];
    ResolvedMaterial rm{m};
    if (m.translucency) {
      rm.translucency = fromGltfTranslucency(*m.translucency, m, primitiveOf[i]);
    } else if (m.volume) {
      rm.translucency = ResolvedTranslucency{};
      ownThickness(*rm.translucency, m, primitiveOf[i]);
    }
    materials.push_back(rm);
  }
  return materials;
}

void applyOverride(const MaterialOverride& o, ResolvedMaterial& rm, const Material& gltf, const Primitive* primitive) {
  if (o.baseColorFactor) rm.base.baseColorFactor = glm::vec4(*o.baseColorFactor);
  if (o.metallicFactor) rm.base.metallicFactor = static_cast<float>(*o.metallicFactor);
  if (o.roughnessFactor) rm.base.roughnessFactor = static_cast<float>(*o.roughnessFactor);
  if (o.emissiveFactor) rm.base.emissiveFactor = glm::vec3(*o.emissiveFactor);
  if (o.ior) rm.base.ior = static_cast<float>(*o.ior);
  if (o.specularFactor) rm.base.specularFactor = static_cast<float>(*o.specularFactor);
  if (o.specularColorFactor) rm.base.specularColorFactor = glm::vec3(*o.specularColorFactor);
  if (o.clearcoatFactor) rm.base.clearcoatFactor = static_cast<float>(*o.clearcoatFactor);
  if (o.clearcoatRoughnessFactor) rm.base.clearcoatRoughnessFactor = static_cast<float>(*o.clearcoatRoughnessFactor);
  if (o.sheenColorFactor) rm.base.sheenColorFactor = glm::vec3(*o.sheenColorFactor);
  if (o.sheenRoughnessFactor) rm.base.sheenRoughnessFactor = static_cast<float>(*o.sheenRoughnessFactor);
  if (o.iridescenceFactor) rm.base.iridescenceFactor = static_cast<float>(*o.iridescenceFactor);
  if (o.iridescenceIor) rm.base.iridescenceIor = static_cast<float>(*o.iridescenceIor);
  if (o.iridescenceThicknessMinimum) rm.base.iridescenceThicknessMinimum = static_cast<float>(*o.iridescenceThicknessMinimum);
  if (o.iridescenceThicknessMaximum) rm.base.iridescenceThicknessMaximum = static_cast<float>(*o.iridescenceThicknessMaximum);
  if (o.anisotropyStrength) rm.base.anisotropyStrength = static_cast<float>(*o.anisotropyStrength);
  if (o.anisotropyRotation) rm.base.anisotropyRotation = static_cast<float>(*o.anisotropyRotation);
  for (size_t s = 0; s < kTextureSlotCount; ++s) {
    if (!o.textures[s]) continue;
    TextureRef& ref = rm.base.*textureSlotOf(TextureSlot(s));
    const std::optional<SceneTexture>& given = *o.textures[s];
    rm.sceneTextureUris[s] = given ? given->uri : "";
    if (!given)
      ref = {};
    else if (given->texCoord)
      ref.texCoord = *given->texCoord;
  }
  if (!o.translucency) return;
  if (*o.translucency)
    rm.translucency = fromSceneTranslucency(**o.translucency, gltf, primitive, o.pointer);
  else
    rm.translucency.reset();
}

// "'skin' (0), 'eyes' (1)", the first eight, then how many more: what a match could have named.
std::string materialNames(const Model& model) {
  constexpr size_t kNamed = 8;
  std::string out;
  for (size_t i = 0; i < std::min(kNamed, model.materials.size()); ++i)
    if (model.materials[i].copyOf < 0) out += (out.empty() ? "'" : ", '") + model.materials[i].name + "' (" + std::to_string(i) + ")";
  if (model.materials.size() > kNamed) out += " and " + std::to_string(model.materials.size() - kNamed) + " more";
  return out.empty() ? "none" : out;
}

// The scene's overrides in order, later ones winning; a match that selects nothing is an error.
// An override matches the glTF material a material draws as (`sources`, variantSources).
void applyOverrides(const std::vector<MaterialOverride>& overrides, const Model& model, const std::vector<int>& sources,
                    const std::vector<const Primitive*>& primitiveOf, std::vector<ResolvedMaterial>& materials) {
  std::vector<Problem> problems;
  for (const MaterialOverride& o : overrides) {
    bool any = false;
    for (size_t i = 0; i < materials.size(); ++i) {
      if (!matches(o.match, model, sources[i])) continue;
      any = true;
      applyOverride(o, materials[i], model.materials[sources[i]], primitiveOf[i]);
    }
    if (!any) {
      const std::string what = o.match.kind == MaterialMatch::Kind::Name ? "no material is named '" + o.match.name + "'"
                                                                         : "no material has index " + std::to_string(o.match.index);
      problems.push_back({o.pointer + "/match", what + " (the model's materials: " + materialNames(model) + ")"});
    }
  }
  if (!problems.empty()) throw InputError(problems);
}

}  // namespace

std::string variantList(const Model& model) {
  std::string names;
  for (const std::string& name : model.variants) names += (names.empty() ? "'" : ", '") + name + "'";
  return names;
}

std::string modelChoices(const Model& model) {
  std::string choices = model.variants.empty() ? "" : "variants (model.variant) " + variantList(model);
  if (!model.animations.empty())
    choices += (choices.empty() ? "" : "; ") + std::string("animations (model.animation) ") + clipList(model.animations);
  return choices;
}

ResolvedScene resolveScene(const SceneDescription& scene, const Model& model) {
  ResolvedScene r;
  r.output = scene.output;
  r.camera = resolveCamera(scene.camera, model, scene.output.width, scene.output.height);
  r.ambient = scene.ambientColor * scene.ambientIntensity;
  if (scene.environment && scene.environment->intensity > 0)
    r.environment =
        ResolvedEnvironment{scene.environment->uri.value_or(""), scene.environment->intensity, glm::radians(scene.environment->rotation)};
  r.lights = resolveLights(scene, model, r.camera, r.environment.has_value());
  r.shadows = scene.shadows;
  if (!scene.shadows.enabled)
    for (Light& l : r.lights) l.castShadows = false;
  r.minLightDistance = 1e-4 * model.bounds.radius;
  std::vector<const Primitive*> primitiveOf(model.materials.size(), nullptr);
  for (const Primitive& p : model.primitives)
    if (!primitiveOf[p.material]) primitiveOf[p.material] = &p;
  const std::vector<int> sources = variantSources(model, scene.variant);
  r.materials = gltfMaterials(model, sources, primitiveOf);
  applyOverrides(scene.materials, model, sources, primitiveOf, r.materials);
  return r;
}

}  // namespace lucent
