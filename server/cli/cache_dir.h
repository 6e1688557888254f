#pragma once
#include <string>

namespace lucent {
// --cache-dir, else $LUCENT_CACHE_DIR, else $XDG_CACHE_HOME/lucent, else ~/.cache/lucent.
std::string cacheDirectory(const std::string& flag);
}  // namespace lucent
