#pragma once
// HTTP errors as RFC 9457 problem details (application/problem+json): type, title, status,
// detail, and the JSON pointers of the scene validation in `errors`.
#include <map>
#include <string>
#include <vector>

#include "core/error.h"

namespace lucent {

struct HttpProblem {
  int status = 500;
  std::string detail;
  std::vector<Problem> errors;
  std::map<std::string, std::string> headers;  // Retry-After for 503
};

// 400 invalid, 422 unrenderable, 413 too large: what an InputError says.
HttpProblem problemFrom(const InputError& e);
HttpProblem problem(int status, std::string detail);

std::string problemJson(const HttpProblem& p);
const char* statusTitle(int status);

}  // namespace lucent
