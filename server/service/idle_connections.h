#pragma once
// IdleConnections: the connections waiting for their next request's first byte (a new one, or
// one kept alive between requests), held by one thread that polls them all, so that no HTTP
// thread waits on a client that sends nothing. A connection that becomes readable goes back to
// the HTTP threads through `ready`; one idle past its deadline, or past `capacity` (the
// longest-held first), is closed. 300 connections that send nothing left /healthz 9.5 s behind
// them when each held a thread of 128; here they hold none.
#include <chrono>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace lucent {

class IdleConnections {
 public:
  using Clock = std::chrono::steady_clock;
  // `ready(fd, requestsLeft)` is called on the poller's thread; it owns the socket from then on.
  // `running()` false: every held connection is closed (the server is stopping).
  IdleConnections(size_t capacity, std::function<void(int fd, size_t requestsLeft)> ready, std::function<bool()> running);
  ~IdleConnections();  // closes what it holds
  IdleConnections(const IdleConnections&) = delete;
  IdleConnections& operator=(const IdleConnections&) = delete;

  // Holds `fd` until its first byte, `deadline`, or the server's stop.
  void add(int fd, size_t requestsLeft, Clock::time_point deadline);
  size_t held() const;

 private:
  struct Connection {
    int fd;
    size_t requestsLeft;
    Clock::time_point deadline;
  };
  void poll();
  void closeAll();

  size_t capacity_;
  std::function<void(int, size_t)> ready_;
  std::function<bool()> running_;
  mutable std::mutex mutex_;
  std::vector<Connection> connections_;  // oldest first
  int wake_[2] = {-1, -1};               // a pipe: add() and the destructor wake the poller
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace lucent
