#include "core/file_resolver.h"

#include <algorithm>
#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/error.h"

namespace lucent {
namespace {

bool hasScheme(const std::string& uri) {
  size_t colon = uri.find(':');
  if (colon == std::string::npos) return false;
  size_t slash = uri.find('/');
  return slash == std::string::npos || colon < slash;
}

}  // namespace

void checkRelativeUri(const std::string& uri, const std::string& where) {
  if (uri.empty()) throw InputError(where, "empty URI");
  // A NUL (from %00) would end the path the operating system sees: "ok.bin%00.png" opens ok.bin.
  if (uri.find('\0') != std::string::npos) throw InputError(where, "URI contains a NUL byte");
  if (hasScheme(uri)) throw InputError(where, "URI '" + uri + "' names a scheme; only relative paths and data: URIs are allowed");
  if (uri[0] == '/' || uri[0] == '\\') throw InputError(where, "absolute path '" + uri + "' is not allowed");
  std::string part;
  for (size_t i = 0; i <= uri.size(); ++i) {
    if (i == uri.size() || uri[i] == '/' || uri[i] == '\\') {
      if (part == "..") throw InputError(where, "path '" + uri + "' escapes its directory with '..'");
      part.clear();
    } else {
      part += uri[i];
    }
  }
}

std::vector<uint8_t> readFile(const std::string& path) {
  // open + fstat, so that a directory or a device is refused by what it is, not by what
  // reading it happens to return.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InputError(path, "cannot open file: " + std::string(std::strerror(errno)));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw InputError(path, "cannot read file: " + std::string(std::strerror(errno)));
  if (!S_ISREG(st.st_mode)) throw InputError(path, S_ISDIR(st.st_mode) ? "is a directory, not a file" : "is not a regular file");
  std::vector<uint8_t> bytes(static_cast<size_t>(st.st_size));
  for (size_t done = 0; done < bytes.size();) {
    const ssize_t n = ::read(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw InputError(path, "cannot read file: " + std::string(n < 0 ? std::strerror(errno) : "it shrank while being read"));
    done += static_cast<size_t>(n);
  }
  return bytes;
}

std::string percentDecode(const std::string& uri) {
  std::string out;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
      out += static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

DirectoryResolver::DirectoryResolver(std::string directory) : directory_(std::move(directory)) {
  std::error_code error;
  root_ = std::filesystem::canonical(directory_.empty() ? "." : directory_, error);
}

std::vector<uint8_t> DirectoryResolver::read(const std::string& uri) const {
  checkRelativeUri(uri, uri);
  const std::string path = directory_.empty() ? uri : directory_ + "/" + uri;
  // '..' is refused above; a symbolic link inside the directory could still lead out of it.
  std::error_code error;
  // Absolute first: a relative path none of whose parts exist stays relative, and would not be
  // inside the root only because it is missing.
  const std::filesystem::path target = std::filesystem::weakly_canonical(std::filesystem::absolute(path, error), error);
  if (!root_.empty() && !target.empty()) {
    const auto [rootEnd, targetIt] = std::mismatch(root_.begin(), root_.end(), target.begin(), target.end());
    if (rootEnd != root_.end()) throw InputError(uri, "leads outside the model's directory (through a symbolic link)");
  }
  return readFile(path);
}

}  // namespace lucent
