#pragma once
// An HTTP request as the service reads it: by media type, a scene (application/json), a bare
// model (model/gltf-binary) or a scene with its files (multipart/form-data, parts matched by
// filename). Kept apart from the routes so that the request parser can be tested and fuzzed
// without a renderer.
#include <httplib.h>

#include "render_service.h"

namespace lucent {

// Throws InputError (too many parts, no scene part) or HttpProblem (415 for another type).
ServiceRequest serviceRequestFrom(const httplib::Request& req, const ServiceLimits& limits);

}  // namespace lucent
