#include "core/bake_settings.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/invariant.h"
#include "core/number_text.h"

namespace lucent::bake {
namespace {

using json = nlohmann::json;

// The choices in the order of their enum's values.
constexpr std::string_view kModes[] = {"auto", "texture", "vertex"};
constexpr std::string_view kFalloffs[] = {"none", "linear"};
constexpr std::string_view kLaws[] = {"occlusion", "transmittance"};
static_assert(kModes[int(Mode::Auto)] == "auto" && kModes[int(Mode::Texture)] == "texture" && kModes[int(Mode::Vertex)] == "vertex");
static_assert(kFalloffs[int(Falloff::None)] == "none" && kFalloffs[int(Falloff::Linear)] == "linear");
static_assert(kLaws[int(Law::Occlusion)] == "occlusion" && kLaws[int(Law::Transmittance)] == "transmittance");
// The longest length a scene, a flag or a query may give, the schema's maximum: far past any
// model, and small enough that a ray's far end stays finite.
constexpr double kLongestLength = 1e15;

template <auto member>
json getNumber(const Settings& s) {
  return s.*member;
}
template <auto member>
void setNumber(Settings& s, const json& v) {
  v.get_to(s.*member);
}

// An enum value past its choices (set in code) reads as its number, which no check accepts.
template <auto member, const auto& choices>
json getChoice(const Settings& s) {
  const auto i = static_cast<size_t>(s.*member);
  return i < std::size(choices) ? json(choices[i]) : json(i);
}
template <auto member, const auto& choices>
void setChoice(Settings& s, const json& v) {
  const auto at = std::find(std::begin(choices), std::end(choices), v.get<std::string>());
  LUCENT_CHECK(at != std::end(choices), "a choice is checked (by the schema or problemWith) before it is set");
  s.*member = static_cast<std::remove_reference_t<decltype(s.*member)>>(at - std::begin(choices));
}

json getMaxDistance(const Settings& s) { return s.maxDistance ? json(*s.maxDistance) : json(nullptr); }
void setMaxDistance(Settings& s, const json& v) { s.maxDistance = v.is_null() ? std::nullopt : std::optional<double>(v.get<double>()); }
json getMeanFreePath(const Settings& s) { return {s.meanFreePath.r, s.meanFreePath.g, s.meanFreePath.b}; }
void setMeanFreePath(Settings& s, const json& v) { s.meanFreePath = {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()}; }

using enum SettingKind;

// The flag of a scene name, in kebab case: maxDistance -> max-distance.
std::string kebabCase(std::string_view name) {
  std::string flag;
  for (const char c : name)
    flag += std::isupper(static_cast<unsigned char>(c)) ? std::string("-") + char(std::tolower(c)) : std::string(1, c);
  return flag;
}

template <auto member>
SettingDescription integer(std::string_view name, double min, double max, std::string_view help) {
  return {name, kebabCase(name), Integer, min, max, {}, help, &getNumber<member>, &setNumber<member>};
}
template <auto member, const auto& choices>
SettingDescription choice(std::string_view name, std::string_view help) {
  return {name, kebabCase(name), Choice, 0, 0, choices, help, &getChoice<member, choices>, &setChoice<member, choices>};
}
SettingDescription length(std::string_view name, SettingKind kind, std::string_view help, json (*get)(const Settings&),
                          void (*set)(Settings&, const json&)) {
  return {name, kebabCase(name), kind, 0, kLongestLength, {}, help, get, set};
}

const SettingDescription kSettings[] = {
    choice<&Settings::mode, kModes>(
        "mode", "texture: a map over TEXCOORD_0; vertex: a value a vertex; auto: texture where the UVs exist and do not overlap"),
    integer<&Settings::resolution>("resolution", 16, 8192, "the side of the baked map in texels (texture mode)"),
    integer<&Settings::samples>("samples", 1, 65536, "rays a texel or vertex"),
    length("maxDistance", Length, "the longest ray; unset: half the radius of the bounding sphere", &getMaxDistance, &setMaxDistance),
    choice<&Settings::falloff, kFalloffs>("falloff", "a hit's weight by its distance: none, or linear (0 at max-distance)"),
    choice<&Settings::law, kLaws>(
        "law", "occlusion: the fraction of rays that meet a surface; transmittance: exp(-d / mean-free-path) through the medium"),
    length("meanFreePath", Lengths, "the transmittance law's distance to 1/e, R,G,B", &getMeanFreePath, &setMeanFreePath),
    integer<&Settings::seed>("seed", 0, 4294967295.0, "seed of the ray directions (the same seed, the same map)"),
    integer<&Settings::dilate>("dilate", 0, 64, "texels by which each UV island is grown"),
};

std::string numberText(double v) {
  std::ostringstream text;
  text << std::setprecision(15) << v;  // 4294967295 whole, 1e+15 short
  return text.str();
}

// The longest length a check allows: the table's for what a user gives (in the scene's metres,
// or the flag's model units), any finite one once the scene's are in model units (the baker's).
enum class LengthUnits { AsGiven, InModelUnits };

double longest(const SettingDescription& d, LengthUnits lengths) {
  return lengths == LengthUnits::AsGiven ? d.max : std::numeric_limits<double>::max();
}

bool isLength(const json& v, double max) {
  return v.is_number() && std::isfinite(v.get<double>()) && v.get<double>() > 0 && v.get<double>() <= max;
}

// What a value of the setting is, as an error says it.
std::string expected(const SettingDescription& d, LengthUnits lengths) {
  const std::string range = lengths == LengthUnits::AsGiven ? " above 0 and at most " + numberText(d.max) : " finite and above 0";
  switch (d.kind) {
    case Integer: return "an integer from " + numberText(d.min) + " to " + numberText(d.max);
    case Length: return "a number" + range;
    case Lengths:
      return lengths == LengthUnits::AsGiven ? "one number or three (R,G,B), each" + range : "three numbers (R, G, B), each" + range;
    case Choice: {
      std::string out;
      for (size_t i = 0; i < d.choices.size(); ++i)
        out += (i == 0 ? "" : i + 1 == d.choices.size() ? " or " : ", ") + std::string(d.choices[i]);
      return out;
    }
  }
  invariantViolated("a known SettingKind", std::string(d.name), __FILE__, __LINE__);
}

bool accepts(const SettingDescription& d, const json& v, LengthUnits lengths) {
  const double max = longest(d, lengths);
  switch (d.kind) {
    case Integer:
      return v.is_number() && v.get<double>() >= d.min && v.get<double>() <= d.max && v.get<double>() == std::floor(v.get<double>());
    case Length: return isLength(v, max) || (v.is_null() && d.get(Settings{}).is_null());
    case Lengths: return v.is_array() && v.size() == 3 && std::all_of(v.begin(), v.end(), [&](const json& c) { return isLength(c, max); });
    case Choice: return v.is_string() && std::find(d.choices.begin(), d.choices.end(), v.get<std::string>()) != d.choices.end();
  }
  invariantViolated("a known SettingKind", std::string(d.name), __FILE__, __LINE__);
}

// A number where the whole text is one, else the text (which no numeric kind accepts).
json numberOrText(const std::string& text) {
  const std::optional<double> v = finiteNumber(text);
  return v ? json(*v) : json(text);
}

bool isDigits(const std::string& text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c); });
}

// The text as the schema's form: a number, three numbers ("D" is all three), or a string. An
// integer is written in digits alone, as parseInteger reads one (not 1e2, 0x40, +64 or 64.0).
json fromText(const SettingDescription& d, const std::string& text) {
  if (d.kind == Choice || (d.kind == Integer && !isDigits(text))) return text;
  if (d.kind != Lengths) return numberOrText(text);
  json channels = json::array();
  for (size_t start = 0;;) {
    const size_t comma = text.find(',', start);
    channels.push_back(numberOrText(text.substr(start, comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (channels.size() == 1) channels = {channels[0], channels[0], channels[0]};
  return channels;
}

// A setting's value as its flag takes it: 512, auto, 0.001,0.001,0.001.
std::string asText(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_null()) return "null";
  if (!v.is_array()) return numberText(v.get<double>());
  std::string out;
  for (const json& c : v) out += (out.empty() ? "" : ",") + numberText(c.get<double>());
  return out;
}

}  // namespace

std::span<const SettingDescription> userSettings() { return kSettings; }

// The setting whose `field` is `value`; nullptr if none.
template <typename Field>
const SettingDescription* settingWith(Field SettingDescription::*field, std::string_view value) {
  const auto at = std::find_if(std::begin(kSettings), std::end(kSettings), [&](const SettingDescription& d) { return d.*field == value; });
  return at == std::end(kSettings) ? nullptr : &*at;
}

const SettingDescription* settingNamed(std::string_view name) { return settingWith(&SettingDescription::name, name); }
const SettingDescription* settingFlagged(std::string_view flag) { return settingWith(&SettingDescription::flag, flag); }

std::string flagOf(const std::string& name) {
  const SettingDescription* d = settingNamed(name);
  return d ? std::string(d->flag) : name;
}

bool accepted(const SettingDescription& d, const json& value) { return accepts(d, value, LengthUnits::AsGiven); }

std::optional<std::string> problemWith(const SettingDescription& d, const json& value) {
  if (accepted(d, value)) return std::nullopt;
  return "expects " + expected(d, LengthUnits::AsGiven);
}

std::optional<std::pair<const SettingDescription*, std::string>> firstProblem(const Settings& s) {
  for (const SettingDescription& d : kSettings) {
    const json value = d.get(s);
    if (!accepts(d, value, LengthUnits::InModelUnits))
      return std::pair{&d, std::string(d.name) + " expects " + expected(d, LengthUnits::InModelUnits) + ", got " + asText(value)};
  }
  return std::nullopt;
}

void setFromText(Settings& s, const SettingDescription& d, const std::string& text, const std::string& where) {
  const json value = fromText(d, text);
  if (const std::optional<std::string> problem = problemWith(d, value)) throw InputError(where, *problem + ", got '" + text + "'");
  d.set(s, value);
}

std::string rangeAndDefault(const SettingDescription& d) {
  const json fallback = d.get(Settings{});
  return expected(d, LengthUnits::AsGiven) + (d.kind == Length || d.kind == Lengths ? ", in the model's units" : "") +
         (fallback.is_null() ? "" : "; default " + asText(fallback));
}

void lengthsInModelUnits(Settings& s, double metresPerUnit) {
  const auto inModelUnits = [&](const json& metres) { return metres.is_null() ? metres : json(metres.get<double>() / metresPerUnit); };
  for (const SettingDescription& d : kSettings) {
    json value = d.get(s);
    if (d.kind == Length) d.set(s, inModelUnits(value));
    if (d.kind != Lengths) continue;
    for (json& channel : value) channel = inModelUnits(channel);
    d.set(s, value);
  }
}

const char* modeName(Mode m) { return kModes[static_cast<size_t>(m)].data(); }

}  // namespace lucent::bake
