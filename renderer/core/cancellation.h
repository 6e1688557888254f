#pragma once
// Cancellation: how a request's deadline reaches the loops that do its work. The service
// gives each job one with the request's deadline; the loader, the bake and the renderer call
// check() where a loop may run long (a node, a primitive, a batch of bake rays, a frame), so
// a job past its deadline stops within a fraction of a second and frees its worker.
#include <atomic>
#include <chrono>
#include <stdexcept>

namespace lucent {

// Thrown by Cancellation::check(): the work was abandoned, not wrong.
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("the work was cancelled: past its deadline, or its client gave up") {}
};

class Cancellation {
 public:
  using Clock = std::chrono::steady_clock;

  Cancellation() = default;  // never cancelled
  explicit Cancellation(Clock::time_point deadline) : deadline_(deadline) {}

  // From any thread: the next check() throws.
  void cancel() { cancelled_ = true; }
  bool cancelled() const { return cancelled_ || Clock::now() >= deadline_; }
  void check() const {
    if (cancelled()) throw Cancelled();
  }

  // The one that never cancels, for callers with no deadline (the command line, tests).
  static const Cancellation& none() {
    static const Cancellation never;
    return never;
  }

 private:
  Clock::time_point deadline_ = Clock::time_point::max();
  std::atomic<bool> cancelled_{false};
};

}  // namespace lucent
