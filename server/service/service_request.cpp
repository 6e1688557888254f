#include "service/service_request.h"

#include <httplib.h>

#include "service/problem.h"

namespace lucent {
namespace {

std::string mediaType(const httplib::Request& req) {
  std::string type = req.get_header_value("Content-Type");
  type = type.substr(0, type.find(';'));
  for (char& c : type) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  while (!type.empty() && type.back() == ' ') type.pop_back();
  return type;
}

void checkPartCount(const httplib::Request& req, const ServiceLimits& limits) {
  if (req.files.size() > limits.maxParts)
    throw InputError(
        "", "the request has " + std::to_string(req.files.size()) + " parts; at most " + std::to_string(limits.maxParts) + " are allowed",
        InputErrorKind::TooLarge);
}

std::vector<uint8_t> bytesOf(const std::string& s) { return {s.begin(), s.end()}; }

// A multipart body's parts: the one named `special` (the scene, or the model file; the last of
// that name), returned, and every other in `files` by its filename (else its name); nullptr
// when no part has that name.
const httplib::MultipartFormData* splitParts(const httplib::Request& req, const ServiceLimits& limits, const std::string& special,
                                             UploadedFiles& files) {
  checkPartCount(req, limits);
  const httplib::MultipartFormData* chosen = nullptr;
  for (const auto& [name, part] : req.files) {
    if (name == special)
      chosen = &part;
    else
      files.add(part.filename.empty() ? name : part.filename, bytesOf(part.content));
  }
  return chosen;
}

}  // namespace

ServiceRequest serviceRequestFrom(const httplib::Request& req, const ServiceLimits& limits) {
  ServiceRequest r;
  for (const auto& [name, value] : req.params) r.query.emplace(name, value);
  const std::string type = mediaType(req);
  if (type == "multipart/form-data") {
    const httplib::MultipartFormData* scene = splitParts(req, limits, "scene", r.files);
    if (!scene) throw InputError("", "a multipart request needs a part named 'scene' holding the scene JSON");
    r.sceneJson = scene->content;
  } else if (type == "application/json") {
    r.sceneJson = req.body;
  } else if (type == "model/gltf-binary") {
    r.bareModel = bytesOf(req.body);
  } else {
    throw HttpProblem(problem(415, "Content-Type '" + req.get_header_value("Content-Type") +
                                       "' is not accepted: send multipart/form-data, application/json or model/gltf-binary"));
  }
  return r;
}

StoredModel modelUploadFrom(const httplib::Request& req, const ServiceLimits& limits) {
  StoredModel m;
  const std::string type = mediaType(req);
  if (type == "model/gltf-binary") {
    m.name = "model.glb";
    m.bytes = bytesOf(req.body);
  } else if (type == "multipart/form-data") {
    const httplib::MultipartFormData* model = splitParts(req, limits, "model", m.files);
    if (!model) throw InputError("", "a multipart model upload needs a part named 'model' holding the .glb or .gltf");
    m.name = model->filename.empty() ? "model.glb" : model->filename;
    m.bytes = bytesOf(model->content);
  } else {
    throw HttpProblem(problem(415, "Content-Type '" + req.get_header_value("Content-Type") +
                                       "' is not accepted for a model: send model/gltf-binary or multipart/form-data"));
  }
  return m;
}

}  // namespace lucent
