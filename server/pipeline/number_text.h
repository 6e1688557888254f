#pragma once
// Numbers given as text, by a command-line flag or a query parameter: the whole text must be
// the number, within its range, else an InputError at `where` that says the range.
#include <cstdint>
#include <string>

namespace lucent {

// An integer from lo to hi: "expects an integer from lo to hi, got '...'".
uint64_t parseInteger(const std::string& where, const std::string& value, uint64_t lo, uint64_t hi);

// A finite number from lo to hi, whole when T is integral: "expects a number from lo to hi".
template <typename T>
T parseNumber(const std::string& where, const std::string& value, double lo, double hi);

// A finite number above lo (not lo itself) and at most hi: "expects a number above lo and at most hi".
double parseNumberAbove(const std::string& where, const std::string& value, double lo, double hi);

}  // namespace lucent
