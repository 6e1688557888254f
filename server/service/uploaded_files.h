#pragma once
// UploadedFiles: what a request may read, and nothing else. The files uploaded with it
// (multipart parts, matched by filename) and data: URIs; an absolute path, "..", file:,
// http: or any other scheme is refused before anything is looked up, and the server's
// own disk is never opened.
#include <map>
#include <string>
#include <vector>

#include "core/file_resolver.h"
#include "model/model.h"

namespace lucent {

class UploadedFiles : public FileResolver {
 public:
  void add(std::string name, std::vector<uint8_t> bytes) { files_[std::move(name)] = std::move(bytes); }
  std::vector<uint8_t> read(const std::string& uri) const override;
  // A URI named by the scene: refused at `pointer` if it could reach outside the request.
  std::vector<uint8_t> readAt(const std::string& uri, const std::string& pointer) const;
  // Content hash of every uploaded file but `except`: with the model's bytes, the model cache key.
  std::string contentHash(const std::string& except) const;
  size_t size() const { return files_.size(); }
  uint64_t bytes() const;  // of every file

 private:
  std::map<std::string, std::vector<uint8_t>> files_;
};

bool isDataUri(const std::string& uri);
// The bytes of a data: URI (base64 or percent-encoded); InputError at `pointer` if malformed.
std::vector<uint8_t> decodeDataUri(const std::string& uri, const std::string& pointer);

}  // namespace lucent
