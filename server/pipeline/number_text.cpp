#include "pipeline/number_text.h"

#include <cctype>
#include <cmath>
#include <optional>
#include <sstream>
#include <type_traits>

#include "core/error.h"

namespace lucent {
namespace {

// std::stoull and std::stod skip leading white space; the whole text must be the number.
bool startsWithSpace(const std::string& value) { return !value.empty() && std::isspace(static_cast<unsigned char>(value[0])); }

// The finite number the whole of `value` spells, if it does.
std::optional<double> wholeNumber(const std::string& value) {
  try {
    size_t used = 0;
    const double v = std::stod(value, &used);
    if (!startsWithSpace(value) && used == value.size() && std::isfinite(v)) return v;
  } catch (...) {
  }
  return std::nullopt;
}

std::string numberText(double v) {
  std::ostringstream text;
  text << v;
  return text.str();
}

}  // namespace

uint64_t parseInteger(const std::string& where, const std::string& value, uint64_t lo, uint64_t hi) {
  try {
    size_t used = 0;
    const unsigned long long v = std::stoull(value, &used);
    if (!startsWithSpace(value) && used == value.size() && v >= lo && v <= hi) return v;
  } catch (...) {
  }
  throw InputError(where, "expects an integer from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got '" + value + "'");
}

template <typename T>
T parseNumber(const std::string& where, const std::string& value, double lo, double hi) {
  const std::optional<double> v = wholeNumber(value);
  if (v && *v >= lo && *v <= hi && (std::is_floating_point_v<T> || *v == std::floor(*v))) return static_cast<T>(*v);
  throw InputError(where, "expects a number from " + numberText(lo) + " to " + numberText(hi) + ", got '" + value + "'");
}

double parseNumberAbove(const std::string& where, const std::string& value, double lo, double hi) {
  const std::optional<double> v = wholeNumber(value);
  if (v && *v > lo && *v <= hi) return *v;
  throw InputError(where, "expects a number above " + numberText(lo) + " and at most " + numberText(hi) + ", got '" + value + "'");
}

template int parseNumber<int>(const std::string&, const std::string&, double, double);
template uint32_t parseNumber<uint32_t>(const std::string&, const std::string&, double, double);
template double parseNumber<double>(const std::string&, const std::string&, double, double);

}  // namespace lucent
