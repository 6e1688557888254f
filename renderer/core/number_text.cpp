#include "core/number_text.h"

#include <cctype>
#include <cmath>
#include <optional>

#include "core/error.h"

namespace lucent {
namespace {

// std::stoull and std::stod skip leading white space; the whole text must be the number.
bool startsWithSpace(const std::string& value) { return !value.empty() && std::isspace(static_cast<unsigned char>(value[0])); }

}  // namespace

std::optional<double> finiteNumber(const std::string& text) {
  try {
    size_t used = 0;
    const double v = std::stod(text, &used);
    if (!startsWithSpace(text) && used == text.size() && std::isfinite(v)) return v;
  } catch (...) {
  }
  return std::nullopt;
}

uint64_t parseInteger(const std::string& where, const std::string& value, uint64_t lo, uint64_t hi) {
  try {
    size_t used = 0;
    const unsigned long long v = std::stoull(value, &used);
    if (!startsWithSpace(value) && used == value.size() && v >= lo && v <= hi) return v;
  } catch (...) {
  }
  throw InputError(where, "expects an integer from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got '" + value + "'");
}

}  // namespace lucent
