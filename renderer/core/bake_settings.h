#pragma once
// The settings of one thickness bake: what the scene's `bake` object (scene.md), `lucent bake`'s
// flags and POST /v1/bake's query ask for, and what the baker (baker/) takes. One type for all
// of them, and one table of what a user may set: each setting's names, kind, range and help.
// The defaults are Settings' initialisers; schemas/scene.schema.json states the same names,
// ranges and defaults, and tests/scene/bake_settings_test.cpp holds the two equal.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>

#include <glm/glm.hpp>
#include <nlohmann/json_fwd.hpp>

namespace lucent::bake {

enum class Mode { Auto, Texture, Vertex };
enum class Falloff { None, Linear };
// What t says (baking.md): the talk's occlusion, one channel; or the transmittance of a
// medium of a mean free path per channel, three.
enum class Law { Occlusion, Transmittance };
// Low-discrepancy in every product path; independent random only so that the benchmark can
// show what the low-discrepancy sequence buys. Not a setting a user gives.
enum class Sampling { LowDiscrepancy, Independent };

struct Settings {
  Mode mode = Mode::Auto;
  int resolution = 512;               // texture side
  int samples = 64;                   // rays a point
  std::optional<double> maxDistance;  // model units; unset: half the bounding-sphere radius
  Falloff falloff = Falloff::None;
  Law law = Law::Occlusion;
  glm::dvec3 meanFreePath{0.001};  // model units, R G B: the transmittance law's
  uint32_t seed = 0;
  int dilate = 4;  // texels
  Sampling sampling = Sampling::LowDiscrepancy;
  // Refuse a bake that would cast more primary rays than this (0: no limit), so that a
  // request for 8192^2 texels x 65536 rays is an error, not hours of work. Not part of what
  // is baked: it does not change the result or the cache key.
  uint64_t maxRays = 0;
  bool operator==(const Settings&) const = default;
};

// The rays a bake may cast where a budget applies (`lucent render`, the service), by default:
// about two minutes of rays on a 2-core machine, so a render never waits longer for a bake.
inline constexpr uint64_t kDefaultMaxRays = 2'000'000'000;

// What a setting's value is:
// - Integer: a whole number from min to max;
// - Length: a number above 0 and at most max, in the scene's metres (the flags' and the
//   query's model units); `null` where the setting is optional;
// - Lengths: one Length for each of R, G and B (the text "D" or "R,G,B");
// - Choice: one of `choices`.
enum class SettingKind { Integer, Length, Lengths, Choice };

struct SettingDescription {
  std::string_view name;  // the scene's: "maxDistance"
  std::string flag;       // the command line's (--max-distance) and the query's: the name in kebab case
  SettingKind kind;
  double min, max;                            // Integer; Length(s): max only, above 0
  std::span<const std::string_view> choices;  // Choice
  std::string_view help;                      // one line: what it is, for --help
  // The setting as JSON (the schema's form), and set from JSON already within its range.
  nlohmann::json (*get)(const Settings&);
  void (*set)(Settings&, const nlohmann::json&);
};

// Every setting a user may give, in the order --help lists them.
std::span<const SettingDescription> userSettings();
// The description named `name` in the scene or `flag` on the command line; nullptr if none.
const SettingDescription* settingNamed(std::string_view name);
const SettingDescription* settingFlagged(std::string_view flag);
// The flag of the setting named `name` (a BakeError's field), or `name` where it is none:
// "maxDistance" -> "max-distance", "material" -> "material".
std::string flagOf(const std::string& name);

// Why `value` is not a value of the setting (not of its kind, or out of its range), as
// "expects an integer from 16 to 8192"; nullopt when it is one.
std::optional<std::string> problemWith(const SettingDescription& d, const nlohmann::json& value);
// Whether `value` is one (problemWith's nullopt), without saying why not.
bool accepted(const SettingDescription& d, const nlohmann::json& value);
// The first setting of `s` that is not one of its values, with its problem; nullopt when every
// one is. The baker's check (thickness_baker.h): the settings in model units, whose lengths may
// be any finite length above 0 (the table's maximum is for lengths as a user gives them).
std::optional<std::pair<const SettingDescription*, std::string>> firstProblem(const Settings& s);

// Sets one setting from text (a flag's or a query parameter's): InputError at `where` for a
// value that is not of its kind or not within its range.
void setFromText(Settings& s, const SettingDescription& d, const std::string& text, const std::string& where);
// Its range and default, for --help: "an integer from 16 to 8192; default 512".
std::string rangeAndDefault(const SettingDescription& d);

// The scene states lengths in metres (model.metresPerUnit); the baker measures in the model's
// units. Divides every Length and Lengths setting.
void lengthsInModelUnits(Settings& s, double metresPerUnit);

// Values a point: 1 (occlusion) or 3 (transmittance, R G B).
inline int channelsOf(Law law) { return law == Law::Transmittance ? 3 : 1; }

// The mode as the scene spells it: "auto", "texture", "vertex".
const char* modeName(Mode m);

}  // namespace lucent::bake
