#pragma once
// Numbers given as text, by a command-line flag or a query parameter: the whole text must be
// the number (no white space before it, nothing after it).
#include <cstdint>
#include <optional>
#include <string>

namespace lucent {

// The finite number the whole of `text` spells (no leading white space, nothing after it).
std::optional<double> finiteNumber(const std::string& text);

// An integer from lo to hi: "expects an integer from lo to hi, got '...'".
uint64_t parseInteger(const std::string& where, const std::string& value, uint64_t lo, uint64_t hi);

}  // namespace lucent
