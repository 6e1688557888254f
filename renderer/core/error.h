#pragma once
// The errors lucent reports to its users. Every failure a user can cause is an
// InputError: it names what was wrong and where (a JSON pointer into the scene, or a
// file and the glTF object inside it), and maps to exit status 2 / HTTP 400 or 422.
// Anything else (a Vulkan failure, a full disk) is a plain std::runtime_error: exit 1.
#include <stdexcept>
#include <string>
#include <vector>

namespace lucent {

struct Problem {
  std::string pointer;  // JSON pointer ("/lights/0/intensity") or a location such as "model.glb: /meshes/3"
  std::string message;
};

enum class InputErrorKind {
  Invalid,       // the request is malformed or breaks a rule (HTTP 400)
  Unrenderable,  // well-formed, but cannot be rendered as asked (HTTP 422)
  TooLarge,      // over a size limit (HTTP 413)
};

class InputError : public std::runtime_error {
 public:
  InputError(std::vector<Problem> problems, InputErrorKind kind = InputErrorKind::Invalid);
  InputError(std::string pointer, std::string message, InputErrorKind kind = InputErrorKind::Invalid);

  const std::vector<Problem>& problems() const { return problems_; }
  InputErrorKind kind() const { return kind_; }

 private:
  std::vector<Problem> problems_;
  InputErrorKind kind_;
};

// One line per problem: "POINTER: MESSAGE".
std::string describe(const std::vector<Problem>& problems);

// Warnings that do not stop a render (skipped point primitives, BLEND drawn as MASK...).
struct Warnings {
  std::vector<std::string> lines;
  void add(std::string line) { lines.push_back(std::move(line)); }
};

}  // namespace lucent
