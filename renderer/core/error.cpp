#include "core/error.h"

namespace lucent {

namespace {

// Control characters as \xNN: a NUL from a hostile URI would otherwise cut what() short.
std::string printable(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t') {
      static const char* hex = "0123456789abcdef";
      out += {'\\', 'x', hex[(c >> 4) & 15], hex[c & 15]};
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

std::string describe(const std::vector<Problem>& problems) {
  std::string text;
  for (const Problem& p : problems) {
    if (!text.empty()) text += '\n';
    text += printable(p.pointer.empty() ? std::string("/") : p.pointer) + ": " + printable(p.message);
  }
  return text;
}

InputError::InputError(std::vector<Problem> problems, InputErrorKind kind)
    : std::runtime_error(describe(problems)), problems_(std::move(problems)), kind_(kind) {}

InputError::InputError(std::string pointer, std::string message, InputErrorKind kind)
    : InputError(std::vector<Problem>{{std::move(pointer), std::move(message)}}, kind) {}

}  // namespace lucent
