#pragma once
// An HTTP request as the service reads it: by media type, a scene (application/json), a bare
// model (model/gltf-binary) or a scene with its files (multipart/form-data, parts matched by
// filename). Kept apart from the routes so that the request parser can be tested and fuzzed
// without a renderer.
#include <httplib.h>

#include "service/model_store.h"
#include "service/render_service.h"

namespace lucent {

// Throws InputError (too many parts, no scene part) or HttpProblem (415 for another type).
ServiceRequest serviceRequestFrom(const httplib::Request& req, const ServiceLimits& limits);

// A model upload (POST /v1/models): a GLB body (model/gltf-binary), or multipart/form-data
// with the model file in a part named "model" (its filename names it) and the files it
// refers to in the other parts, matched by filename. Throws as serviceRequestFrom does.
StoredModel modelUploadFrom(const httplib::Request& req, const ServiceLimits& limits);

}  // namespace lucent
