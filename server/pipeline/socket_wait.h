#pragma once
// Waiting on a socket until a deadline, in slices short enough that a wait can also end when
// the caller stops wanting it (a server being stopped). Shared by the HTTP connections'
// deadlines (deadline_server.h) and the shared bake cache's commands (redis_bake_store.h).
#include <poll.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <functional>

namespace lucent {

// Whether `events` happen on `fd` before `deadline`; false at once when `keepWaiting` turns false.
inline bool waitFor(int fd, short events, std::chrono::steady_clock::time_point deadline, const std::function<bool()>& keepWaiting = {}) {
  for (;;) {
    const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0 || (keepWaiting && !keepWaiting())) return false;
    pollfd p{fd, events, 0};
    const int r = ::poll(&p, 1, static_cast<int>(std::min<int64_t>(left, 100)));
    if (r > 0) return true;
    if (r < 0 && errno != EINTR) return false;
  }
}

// Whether `fd` has something to read (or has hung up) now, without waiting.
inline bool readableNow(int fd) {
  pollfd p{fd, POLLIN, 0};
  return ::poll(&p, 1, 0) > 0;
}

}  // namespace lucent
