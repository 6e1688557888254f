#pragma once
// Invariants: conditions that hold unless lucent has a bug (pbrt's CHECK, Filament's
// assert_invariant). A broken one throws InvariantViolation, a std::logic_error naming the
// condition and the place, never an InputError: it is not the input's fault, so the command
// line reports it as an internal error (exit 1) and the service as a 500.
#include <stdexcept>
#include <string>

namespace lucent {

class InvariantViolation : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

[[noreturn]] inline void invariantViolated(const char* condition, const std::string& why, const char* file, int line) {
  throw InvariantViolation(std::string("internal error: ") + condition + " does not hold at " + file + ":" + std::to_string(line) + " (" +
                           why + ")");
}

}  // namespace lucent

#define LUCENT_CHECK(condition, why) ((condition) ? static_cast<void>(0) : ::lucent::invariantViolated(#condition, why, __FILE__, __LINE__))
