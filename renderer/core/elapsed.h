#pragma once
// Milliseconds since a point on the steady clock: every stage timing (-v, Server-Timing, the
// stats of a frame) and every benchmark's.
#include <chrono>

namespace lucent {

inline double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace lucent
