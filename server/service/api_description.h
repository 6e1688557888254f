#pragma once
// The service's HTTP API as OpenAPI 3.1 (schemas/openapi.json, compiled in): served at
// GET /v1/openapi.json, and read by the routes, which refuse to register a path and method it
// does not describe, so that a route cannot be added without its description.
#include <string>
#include <vector>

namespace lucent {

const std::string& apiDescriptionText();

// Whether the description has `method` (get, post) on `path`, as it writes it ("/samples/{name}").
bool describesRoute(const std::string& method, const std::string& path);

}  // namespace lucent
