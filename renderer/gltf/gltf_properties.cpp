#include "gltf/gltf_properties.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/checked_math.h"
#include "core/error.h"

namespace lucent {
namespace {

using nlohmann::json;

enum class Type { Integer, Number, NumberArray, Text };

// A property: where it is (a JSON pointer in which `*` is every member or element and `**` any
// depth), its type, and for an integer its range (for a number array, its length).
struct Property {
  std::string_view pattern;
  Type type;
  int64_t min = 0, max = 0;
};

// tinygltf keeps indices, sparse counts and sparse offsets as `int`, sizes as `size_t`; 2^53 is
// the largest integer a JSON number carries exactly (and well past any file lucent opens).
constexpr int64_t kInt = INT_MAX;
constexpr int64_t kSize = int64_t(1) << 53;
constexpr Property index(std::string_view p) { return {p, Type::Integer, 0, kInt}; }
constexpr Property integer(std::string_view p, int64_t min, int64_t max) { return {p, Type::Integer, min, max}; }
constexpr Property number(std::string_view p) { return {p, Type::Number}; }
constexpr Property numbers(std::string_view p, int64_t length) { return {p, Type::NumberArray, length, length}; }
constexpr Property text(std::string_view p) { return {p, Type::Text}; }

// glTF 2.0's schema (section 5) and the extensions' schemas, for what lucent or tinygltf reads.
const Property kProperties[] = {
    index("/scene"),
    index("/scenes/*/nodes/*"),
    index("/nodes/*/children/*"),
    index("/nodes/*/mesh"),
    index("/nodes/*/camera"),
    index("/nodes/*/skin"),
    numbers("/nodes/*/matrix", 16),
    numbers("/nodes/*/translation", 3),
    numbers("/nodes/*/rotation", 4),
    numbers("/nodes/*/scale", 3),
    index("/nodes/*/extensions/KHR_lights_punctual/light"),
    index("/meshes/*/primitives/*/attributes/*"),
    index("/meshes/*/primitives/*/targets/*/*"),
    index("/meshes/*/primitives/*/indices"),
    index("/meshes/*/primitives/*/material"),
    integer("/meshes/*/primitives/*/mode", 0, 6),
    index("/accessors/*/bufferView"),
    integer("/accessors/*/byteOffset", 0, kSize),
    integer("/accessors/*/componentType", 5120, 5126),
    integer("/accessors/*/count", 0, kSize),
    text("/accessors/*/type"),
    integer("/accessors/*/sparse/count", 1, kInt),
    index("/accessors/*/sparse/indices/bufferView"),
    index("/accessors/*/sparse/indices/byteOffset"),
    integer("/accessors/*/sparse/indices/componentType", 5121, 5125),
    index("/accessors/*/sparse/values/bufferView"),
    index("/accessors/*/sparse/values/byteOffset"),
    index("/bufferViews/*/buffer"),
    integer("/bufferViews/*/byteOffset", 0, kSize),
    integer("/bufferViews/*/byteLength", 0, kSize),
    integer("/bufferViews/*/byteStride", 4, 252),
    integer("/buffers/*/byteLength", 0, kSize),
    index("/images/*/bufferView"),
    index("/textures/*/source"),
    index("/textures/*/sampler"),
    integer("/samplers/*/magFilter", 9728, 9729),
    integer("/samplers/*/minFilter", 9728, 9987),
    integer("/samplers/*/wrapS", 10497, 33648),
    integer("/samplers/*/wrapT", 10497, 33648),
    index("/skins/*/inverseBindMatrices"),
    index("/skins/*/skeleton"),
    index("/skins/*/joints/*"),
    index("/animations/*/channels/*/sampler"),
    index("/animations/*/channels/*/target/node"),
    index("/animations/*/samplers/*/input"),
    index("/animations/*/samplers/*/output"),
    number("/cameras/*/perspective/yfov"),
    number("/cameras/*/perspective/znear"),
    number("/cameras/*/perspective/zfar"),
    number("/cameras/*/perspective/aspectRatio"),
    number("/cameras/*/orthographic/xmag"),
    number("/cameras/*/orthographic/ymag"),
    number("/cameras/*/orthographic/znear"),
    number("/cameras/*/orthographic/zfar"),
    numbers("/materials/*/pbrMetallicRoughness/baseColorFactor", 4),
    number("/materials/*/pbrMetallicRoughness/metallicFactor"),
    number("/materials/*/pbrMetallicRoughness/roughnessFactor"),
    numbers("/materials/*/emissiveFactor", 3),
    number("/materials/*/normalTexture/scale"),
    number("/materials/*/occlusionTexture/strength"),
    text("/materials/*/alphaMode"),
    number("/materials/*/alphaCutoff"),
    // Every textureInfo, the core material's and the extensions' alike.
    index("**/*Texture/index"),
    index("**/*Texture/texCoord"),
    numbers("**/extensions/KHR_texture_transform/offset", 2),
    numbers("**/extensions/KHR_texture_transform/scale", 2),
    number("**/extensions/KHR_texture_transform/rotation"),
    index("**/extensions/KHR_texture_transform/texCoord"),
    number("/materials/*/extensions/KHR_materials_emissive_strength/emissiveStrength"),
    number("/materials/*/extensions/KHR_materials_transmission/transmissionFactor"),
    number("/materials/*/extensions/KHR_materials_ior/ior"),
    number("/materials/*/extensions/KHR_materials_specular/specularFactor"),
    numbers("/materials/*/extensions/KHR_materials_specular/specularColorFactor", 3),
    number("/materials/*/extensions/KHR_materials_clearcoat/clearcoatFactor"),
    number("/materials/*/extensions/KHR_materials_clearcoat/clearcoatRoughnessFactor"),
    number("/materials/*/extensions/KHR_materials_clearcoat/clearcoatNormalTexture/scale"),
    numbers("/materials/*/extensions/KHR_materials_sheen/sheenColorFactor", 3),
    number("/materials/*/extensions/KHR_materials_sheen/sheenRoughnessFactor"),
    number("/materials/*/extensions/KHR_materials_iridescence/iridescenceFactor"),
    number("/materials/*/extensions/KHR_materials_iridescence/iridescenceIor"),
    number("/materials/*/extensions/KHR_materials_iridescence/iridescenceThicknessMinimum"),
    number("/materials/*/extensions/KHR_materials_iridescence/iridescenceThicknessMaximum"),
    number("/materials/*/extensions/KHR_materials_anisotropy/anisotropyStrength"),
    number("/materials/*/extensions/KHR_materials_anisotropy/anisotropyRotation"),
    number("/materials/*/extensions/KHR_materials_volume/thicknessFactor"),
    number("/materials/*/extensions/KHR_materials_volume/attenuationDistance"),
    numbers("/materials/*/extensions/KHR_materials_volume/attenuationColor", 3),
    numbers("/materials/*/extensions/KHR_materials_pbrSpecularGlossiness/diffuseFactor", 4),
    numbers("/materials/*/extensions/KHR_materials_pbrSpecularGlossiness/specularFactor", 3),
    number("/materials/*/extensions/KHR_materials_pbrSpecularGlossiness/glossinessFactor"),
    number("/materials/*/extensions/LUCENT_materials_translucency/power"),
    number("/materials/*/extensions/LUCENT_materials_translucency/distortion"),
    number("/materials/*/extensions/LUCENT_materials_translucency/ambient"),
    number("/materials/*/extensions/LUCENT_materials_translucency/scale"),
    numbers("/materials/*/extensions/LUCENT_materials_translucency/tint", 3),
    text("/extensions/KHR_materials_variants/variants/*/name"),
    index("/meshes/*/primitives/*/extensions/KHR_materials_variants/mappings/*/material"),
    index("/meshes/*/primitives/*/extensions/KHR_materials_variants/mappings/*/variants/*"),
    text("/extensions/KHR_lights_punctual/lights/*/type"),
    numbers("/extensions/KHR_lights_punctual/lights/*/color", 3),
    number("/extensions/KHR_lights_punctual/lights/*/intensity"),
    number("/extensions/KHR_lights_punctual/lights/*/range"),
    number("/extensions/KHR_lights_punctual/lights/*/spot/innerConeAngle"),
    number("/extensions/KHR_lights_punctual/lights/*/spot/outerConeAngle"),
};

std::vector<std::string_view> segments(std::string_view pattern) {
  std::vector<std::string_view> out;
  while (!pattern.empty()) {
    pattern.remove_prefix(1);  // the "/"
    const size_t end = pattern.find('/');
    out.push_back(pattern.substr(0, end));
    pattern = end == std::string_view::npos ? std::string_view() : pattern.substr(end);
  }
  return out;
}

// A segment as a key: exact, "*", or "*Suffix" (every key that ends so).
bool keyMatches(std::string_view segment, std::string_view key) {
  if (segment == "*") return true;
  if (segment.front() == '*') return key.size() > segment.size() - 1 && key.substr(key.size() - (segment.size() - 1)) == segment.substr(1);
  return key == segment;
}

// Walks the document once a property, the pointer it is at kept as a stack of keys and
// indices and written out only for a refusal: formatting it at every node of a document of
// long keys cost the length of the key at each of millions of nodes.
class Checker {
 public:
  Checker(const json& doc, const std::string& name, const Cancellation& cancel) : doc_(doc), name_(name), cancel_(cancel) {}

  void check(const Property& property) {
    property_ = &property;
    const bool anyDepth = property.pattern.substr(0, 2) == "**";
    segments_ = segments(anyDepth ? property.pattern.substr(2) : property.pattern);
    visit(doc_, 0, anyDepth);
  }

 private:
  struct Step {
    const std::string* key;  // null: an array element
    size_t index;
  };

  void visit(const json& value, size_t segment, bool anyDepth) {
    if ((++visited_ & 0xFFFF) == 0) cancel_.check();
    if (segment == segments_.size()) return checkValue(value);
    if (anyDepth) forEachChild(value, [&](const json& child) { visit(child, segment, true); });
    const std::string_view key = segments_[segment];
    if (value.is_object()) {
      for (auto it = value.begin(); it != value.end(); ++it)
        if (keyMatches(key, it.key())) within({&it.key(), 0}, [&] { visit(it.value(), segment + 1, false); });
    } else if (value.is_array() && key == "*") {
      for (size_t i = 0; i < value.size(); ++i) within({nullptr, i}, [&] { visit(value[i], segment + 1, false); });
    }
  }

  template <typename Visit>
  void within(Step step, Visit&& visit) {
    path_.push_back(step);
    visit();
    path_.pop_back();
  }

  // Every child but `extras`, which is the application's own and has no schema.
  template <typename Visit>
  void forEachChild(const json& value, Visit&& visit) {
    if (value.is_object()) {
      for (auto it = value.begin(); it != value.end(); ++it)
        if (it.key() != "extras") within({&it.key(), 0}, [&] { visit(it.value()); });
    } else if (value.is_array()) {
      for (size_t i = 0; i < value.size(); ++i) within({nullptr, i}, [&] { visit(value[i]); });
    }
  }

  void checkValue(const json& v) const {
    const Property& p = *property_;
    switch (p.type) {
      case Type::Text:
        if (!v.is_string()) refuse("must be a string");
        return;
      case Type::Number:
        if (!isFloat(v)) refuse("must be a number a 32-bit float holds (at most 3.4e38 in magnitude), got " + v.dump());
        return;
      case Type::NumberArray:
        if (!v.is_array() || int64_t(v.size()) != p.min || !std::all_of(v.begin(), v.end(), isFloat))
          refuse("must be an array of " + std::to_string(p.min) + " numbers, each one a 32-bit float holds");
        return;
      case Type::Integer: {
        const bool inRange = v.is_number_unsigned()  ? v.get<uint64_t>() >= uint64_t(p.min) && v.get<uint64_t>() <= uint64_t(p.max)
                             : v.is_number_integer() ? v.get<int64_t>() >= p.min && v.get<int64_t>() <= p.max
                                                     : false;
        if (!inRange) refuse("must be an integer from " + std::to_string(p.min) + " to " + std::to_string(p.max) + ", got " + v.dump());
        return;
      }
    }
  }

  // Every number lucent reads becomes a float: 1e308 would be infinite, and so would the image.
  static bool isFloat(const json& v) { return v.is_number() && std::abs(v.get<double>()) <= std::numeric_limits<float>::max(); }

  [[noreturn]] void refuse(const std::string& what) const {
    std::string at;
    for (const Step& s : path_) at += "/" + (s.key ? *s.key : std::to_string(s.index));
    throw InputError(name_ + ": " + at, what);
  }

  const json& doc_;
  std::string name_;
  const Cancellation& cancel_;
  const Property* property_ = nullptr;
  std::vector<std::string_view> segments_;
  std::vector<Step> path_;
  uint64_t visited_ = 0;
};

// After the table: every value read here has its type and range.
void checkImageViews(const json& doc, const std::string& name) {
  const auto array = [&](const char* key) -> const json& {
    static const json kNone = json::array();
    const auto it = doc.find(key);
    return it != doc.end() && it->is_array() ? *it : kNone;
  };
  const json &images = array("images"), &views = array("bufferViews"), &buffers = array("buffers");
  for (const json& image : images) {
    if (!image.is_object() || !image.contains("bufferView") || image["bufferView"].get<size_t>() >= views.size()) continue;
    const size_t index = image["bufferView"].get<size_t>();
    const json& view = views[index];
    if (!view.is_object() || !view.contains("buffer") || view["buffer"].get<size_t>() >= buffers.size()) continue;
    const json& buffer = buffers[view["buffer"].get<size_t>()];
    const uint64_t offset = view.value<uint64_t>("byteOffset", 0), length = view.value<uint64_t>("byteLength", 0);
    if (!insideRange(offset, length, buffer.is_object() ? buffer.value<uint64_t>("byteLength", 0) : 0))
      throw InputError(name + ": /bufferViews/" + std::to_string(index), "byteOffset " + std::to_string(offset) + " + byteLength " +
                                                                             std::to_string(length) +
                                                                             " of an image's view runs past its buffer's byteLength");
  }
}

}  // namespace

void checkGltfProperties(const json& doc, const std::string& name, const Cancellation& cancel) {
  if (!doc.is_object()) return;  // tinygltf says what it is instead
  Checker checker(doc, name, cancel);
  for (const Property& p : kProperties) checker.check(p);
  checkImageViews(doc, name);
}

}  // namespace lucent
