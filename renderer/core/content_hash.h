#pragma once
// SHA-256 through OpenSSL: the content addresses of the bake cache, the model cache and the
// images a scene names (gpu_scene.h).
#include <cstddef>
#include <memory>
#include <string>

namespace lucent {

class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;
  void update(const void* data, size_t bytes);
  void update(const std::string& s) { update(s.data(), s.size()); }
  std::string hex();     // finishes the digest
  std::string digest();  // 32 raw bytes; finishes the digest

 private:
  struct Ctx;
  std::unique_ptr<Ctx> ctx_;
};

std::string sha256Hex(const void* data, size_t bytes);

}  // namespace lucent
