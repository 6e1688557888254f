#include "service/problem.h"

#include <nlohmann/json.hpp>

namespace lucent {

const char* statusTitle(int status) {
  switch (status) {
    case 400: return "Invalid scene or model";
    case 403: return "Cross-site request refused";
    case 404: return "Not found";
    case 405: return "Method not allowed";
    case 411: return "Length required";
    case 413: return "Too large";
    case 415: return "Unsupported media type";
    case 421: return "Host not served";
    case 422: return "Cannot be rendered";
    case 503: return "Busy";
    case 504: return "Past the request deadline";
    default: return "Internal error";
  }
}

HttpProblem problemFrom(const InputError& e) {
  HttpProblem p;
  p.status = e.kind() == InputErrorKind::TooLarge ? 413 : e.kind() == InputErrorKind::Unrenderable ? 422 : 400;
  p.errors = e.problems();
  p.detail = describe(e.problems());
  while (!p.detail.empty() && p.detail.back() == '\n') p.detail.pop_back();
  return p;
}

HttpProblem problem(int status, std::string detail) {
  HttpProblem p;
  p.status = status;
  p.detail = std::move(detail);
  return p;
}

// Where a problem is, as problem+json says it: "pointer" is a JSON pointer (or a query
// parameter, "?material"), "file" the file of the request it is in; "model.glb: /meshes/3" is both.
nlohmann::json location(const std::string& where) {
  const size_t split = where.find(": /");
  if (split != std::string::npos) return {{"file", where.substr(0, split)}, {"pointer", where.substr(split + 2)}};
  if (where.empty() || where[0] == '/' || where[0] == '?') return {{"pointer", where}};
  return {{"file", where}};
}

std::string problemJson(const HttpProblem& p) {
  nlohmann::json j = {{"type", "https://lucent.dev/problems/" + std::to_string(p.status)},
                      {"title", statusTitle(p.status)},
                      {"status", p.status},
                      {"detail", p.detail}};
  if (!p.errors.empty()) {
    j["errors"] = nlohmann::json::array();
    for (const Problem& e : p.errors) {
      nlohmann::json error = location(e.pointer);
      error["message"] = e.message;
      j["errors"].push_back(std::move(error));
    }
  }
  // Messages may quote bytes of a broken upload: invalid UTF-8 is replaced, never an error.
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace lucent
