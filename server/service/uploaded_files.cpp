#include "service/uploaded_files.h"

#include <openssl/evp.h>

#include "core/content_hash.h"
#include "core/error.h"
#include "core/file_resolver.h"

namespace lucent {
namespace {

std::vector<uint8_t> decodeBase64(const std::string& text, const std::string& pointer) {
  std::string clean;
  clean.reserve(text.size());
  for (char c : text)
    if (!std::isspace(static_cast<unsigned char>(c))) clean += c;
  if (clean.size() % 4) throw InputError(pointer, "data: URI: base64 length is not a multiple of 4");
  std::vector<uint8_t> out(clean.size() / 4 * 3);
  const int n = EVP_DecodeBlock(out.data(), reinterpret_cast<const unsigned char*>(clean.data()), static_cast<int>(clean.size()));
  if (n < 0) throw InputError(pointer, "data: URI: invalid base64");
  size_t padding = 0;
  for (size_t i = clean.size(); i > 0 && clean[i - 1] == '='; --i) ++padding;
  out.resize(static_cast<size_t>(n) - std::min<size_t>(padding, 2));
  return out;
}

}  // namespace

bool isDataUri(const std::string& uri) { return uri.rfind("data:", 0) == 0; }

std::vector<uint8_t> decodeDataUri(const std::string& uri, const std::string& pointer) {
  const size_t comma = uri.find(',');
  if (comma == std::string::npos) throw InputError(pointer, "data: URI without a ',' before its data");
  const std::string header = uri.substr(5, comma - 5), data = uri.substr(comma + 1);
  const bool base64 = header.size() >= 7 && header.compare(header.size() - 7, 7, ";base64") == 0;
  if (base64) return decodeBase64(data, pointer);
  const std::string text = percentDecode(data);
  return std::vector<uint8_t>(text.begin(), text.end());
}

std::vector<uint8_t> UploadedFiles::read(const std::string& uri) const { return readAt(uri, uri); }

std::vector<uint8_t> UploadedFiles::readAt(const std::string& uri, const std::string& pointer) const {
  if (isDataUri(uri)) return decodeDataUri(uri, pointer);
  checkRelativeUri(uri, pointer);
  const auto it = files_.find(uri);
  if (it != files_.end()) return it->second;
  std::string uploaded;
  for (const auto& [name, bytes] : files_) uploaded += (uploaded.empty() ? "" : ", ") + name;
  throw InputError(pointer, "'" + uri + "' was not uploaded with the request (uploaded: " + (uploaded.empty() ? "none" : uploaded) +
                                "); a request may only name its own parts or data: URIs");
}

uint64_t UploadedFiles::bytes() const {
  uint64_t total = 0;
  for (const auto& [name, bytes] : files_) total += bytes.size();
  return total;
}

std::string UploadedFiles::contentHash(const std::string& except) const {
  Sha256 h;
  for (const auto& [name, bytes] : files_) {
    if (name == except) continue;
    h.update(name);
    h.update("\0", 1);
    h.update(sha256Hex(bytes.data(), bytes.size()));
  }
  return h.hex();
}

}  // namespace lucent
