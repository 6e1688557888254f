#include "service_request.h"

#include "problem.h"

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

}  // namespace

ServiceRequest serviceRequestFrom(const httplib::Request& req, const ServiceLimits& limits) {
  ServiceRequest r;
  for (const auto& [name, value] : req.params) r.query.emplace(name, value);
  const std::string type = mediaType(req);
  if (type == "multipart/form-data") {
    checkPartCount(req, limits);
    for (const auto& [name, part] : req.files) {
      if (name == "scene")
        r.sceneJson = part.content;
      else
        r.files.add(part.filename.empty() ? name : part.filename, bytesOf(part.content));
    }
    if (!r.sceneJson) throw InputError("", "a multipart request needs a part named 'scene' holding the scene JSON");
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
    checkPartCount(req, limits);
    bool found = false;
    for (const auto& [name, part] : req.files) {
      if (name == "model" && !found) {
        m.name = part.filename.empty() ? "model.glb" : part.filename;
        m.bytes = bytesOf(part.content);
        found = true;
      } else {
        m.files.add(part.filename.empty() ? name : part.filename, bytesOf(part.content));
      }
    }
    if (!found) throw InputError("", "a multipart model upload needs a part named 'model' holding the .glb or .gltf");
  } else {
    throw HttpProblem(problem(415, "Content-Type '" + req.get_header_value("Content-Type") +
                                       "' is not accepted for a model: send model/gltf-binary or multipart/form-data"));
  }
  return m;
}

}  // namespace lucent
