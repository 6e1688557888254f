#include "cli/cache_dir.h"

#include <cstdlib>

namespace lucent {

std::string cacheDirectory(const std::string& flag) {
  if (!flag.empty()) return flag;
  if (const char* v = std::getenv("LUCENT_CACHE_DIR"); v && *v) return v;
  if (const char* v = std::getenv("XDG_CACHE_HOME"); v && *v) return std::string(v) + "/lucent";
  if (const char* v = std::getenv("HOME"); v && *v) return std::string(v) + "/.cache/lucent";
  return "/tmp/lucent-cache";
}

}  // namespace lucent
