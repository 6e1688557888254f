#pragma once
// Which files a request may read: a FileResolver answers for the files a glTF or a scene
// names, and the URI policy (relative, no "..", no scheme, no NUL) holds for every one.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace lucent {

// Reads the files a glTF names. Implementations decide what may be read: the CLI a
// directory without escapes, the service only the parts uploaded with the request.
class FileResolver {
 public:
  virtual ~FileResolver() = default;
  // The bytes of `uri` (already percent-decoded, never a data: URI), or an InputError.
  virtual std::vector<uint8_t> read(const std::string& uri) const = 0;
};

// Files below one directory; refuses absolute paths, "..", any URI scheme, and symbolic links
// that lead outside the directory.
class DirectoryResolver : public FileResolver {
 public:
  explicit DirectoryResolver(std::string directory);
  std::vector<uint8_t> read(const std::string& uri) const override;

 private:
  std::string directory_;
  std::filesystem::path root_;  // the directory with every link resolved; empty if it does not exist
};

// Refuses a URI that could reach outside the request: absolute, "..", a scheme. Throws InputError.
void checkRelativeUri(const std::string& uri, const std::string& where);

// %XX escapes decoded (URIs in glTF files, data: URIs that are not base64).
std::string percentDecode(const std::string& uri);

// The bytes of a regular file; InputError when it is missing, unreadable, or not a regular file.
std::vector<uint8_t> readFile(const std::string& path);

}  // namespace lucent
