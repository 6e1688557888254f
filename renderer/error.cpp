#include "error.h"

namespace lucent {

std::string describe(const std::vector<Problem>& problems) {
  std::string text;
  for (const Problem& p : problems) {
    if (!text.empty()) text += '\n';
    text += (p.pointer.empty() ? std::string("/") : p.pointer) + ": " + p.message;
  }
  return text;
}

InputError::InputError(std::vector<Problem> problems, InputErrorKind kind)
    : std::runtime_error(describe(problems)), problems_(std::move(problems)), kind_(kind) {}

InputError::InputError(std::string pointer, std::string message, InputErrorKind kind)
    : InputError(std::vector<Problem>{{std::move(pointer), std::move(message)}}, kind) {}

}  // namespace lucent
