#pragma once
// An HTTP request as the service reads it: by media type, a scene (application/json), a bare
// model (model/gltf-binary) or a scene with its files (multipart/form-data, parts matched by
// filename); the service's limits and what it answers. Kept apart from the routes and the
// renderer so that the request parser can be tested and fuzzed without either.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/bake_settings.h"
#include "service/model_store.h"
#include "service/uploaded_files.h"

namespace httplib {
struct Request;
}

namespace lucent {

struct ServiceLimits {
  uint64_t maxBodyBytes = 64ull << 20;
  int64_t maxPixels = 4096 * 4096;
  uint64_t maxTriangles = 5'000'000;
  uint64_t maxGeometryBytes = 1ull << 30;   // decoded geometry of a model (ModelLimits::maxDecodedBytes)
  uint64_t maxTextureBytes = 512ull << 20;  // decoded, all textures of one model
  size_t maxParts = 64;
  int maxJsonDepth = 32;
  int deadlineMs = 30'000;
  uint64_t maxBakeRays = bake::kDefaultMaxRays;
};

struct ServiceRequest {
  std::optional<std::string> sceneJson;           // a scene; absent: `bareModel` as a thumbnail
  std::optional<std::vector<uint8_t>> bareModel;  // model/gltf-binary body
  UploadedFiles files;
  std::multimap<std::string, std::string> query;  // width, height, format; bake settings (material repeats)
};

struct ServiceResponse {
  std::vector<uint8_t> body;
  std::string contentType;
  std::vector<std::pair<std::string, double>> timings;  // stage -> ms, for Server-Timing
  std::map<std::string, std::string> cache;             // cache -> "hit" | "miss" | "reused" | "none"
};

// Throws InputError (too many parts, no scene part) or HttpProblem (415 for another type).
ServiceRequest serviceRequestFrom(const httplib::Request& req, const ServiceLimits& limits);

// A model upload (POST /v1/models): a GLB body (model/gltf-binary), or multipart/form-data
// with the model file in a part named "model" (its filename names it) and the files it
// refers to in the other parts, matched by filename. Throws as serviceRequestFrom does.
StoredModel modelUploadFrom(const httplib::Request& req, const ServiceLimits& limits);

}  // namespace lucent
