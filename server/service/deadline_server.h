#pragma once
// DeadlineServer: cpp-httplib's server with a deadline on each phase of a request. httplib
// bounds each read (a read timeout) but not a request: a client that sends one header line
// every two seconds held an HTTP thread forever, and 26 of them stopped the service answering
// anyone, /healthz included. Here every connection reads through a DeadlineStream: the request
// line and headers must arrive within `headerTimeout` of the request's first byte, the body
// within `bodyTimeout` of the headers' end; past either the connection is closed. httplib's
// thread pool is sized so that slow connections, each held at most that long, leave threads
// for everyone else.
//
// Between requests, and before the first, a connection holds no thread: IdleConnections polls
// every idle one and hands it back to the pool when its next request begins.
//
// Why cpp-httplib still: its protected `process_request(Stream&)` lets a subclass own the
// socket stream, which is all the deadlines need; an event-driven server (Boost.Beast) would
// hold no thread per slow connection, but would replace the request, multipart and response
// code this service has tested.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>

#include <httplib.h>

#include "service/idle_connections.h"

namespace lucent {

struct ConnectionLimits {
  // Bodies being read at once, by the bytes each announces (the most one may be, when chunked):
  // a request past it is refused before its body is read. One body is always admitted.
  uint64_t bodiesInFlightBytes = 256ull << 20;
  std::chrono::milliseconds headerTimeout{5'000};
  std::chrono::milliseconds bodyTimeout{30'000};
  std::chrono::milliseconds keepAliveTimeout{5'000};  // idle before the first request and between two of a connection
  size_t idleConnections = 4096;                      // held at once; past it the longest idle is closed
  std::chrono::milliseconds writeTimeout{30'000};     // a response the client does not read
};

class DeadlineServer : public httplib::Server {
 public:
  // `threads`: the connections served at once (each reading, waiting for a worker, or writing).
  DeadlineServer(const ConnectionLimits& limits, size_t threads);
  ~DeadlineServer() override;

  // For the request being handled on the calling thread (from a pre-routing handler, before its
  // body is read): holds `bytes` of the bodies-in-flight budget until its response is written;
  // false, holding nothing, when the budget cannot take them.
  bool reserveBody(uint64_t bytes);
  // The connection closes after this response: the request's body was left unread.
  void closeAfterResponse();
  uint64_t bodiesInFlight() const { return bodiesInFlight_; }
  // After a bind: the kernel's queue of connections not yet accepted, from httplib's 5 to
  // SOMAXCONN, so that a burst of connections is not made to retry its handshake a second later.
  void widenAcceptQueue();

 private:
  // What the request on a connection's thread holds of the server.
  struct RequestTicket {
    uint64_t reservedBytes = 0;
    bool close = false;
  };
  static thread_local RequestTicket* ticket_;

  // httplib calls this (virtually) on a pool thread for every accepted connection.
  bool process_and_close_socket(socket_t sock) override;
  // Serves the requests that are ready on `sock`, at most `requestsLeft`, then leaves it idle
  // (or closes it).
  bool serve(socket_t sock, size_t requestsLeft);

  ConnectionLimits limits_;
  size_t threads_;
  // The threads connections are served on. Owned here, not by httplib, which deletes its task
  // queue as it stops: IdleConnections may still hand the pool a connection then.
  class PoolHandle;
  bool toPool(std::function<void()> task);  // false, the task dropped, once the pool is shut down
  void shutDownPool();
  std::mutex poolMutex_;
  std::unique_ptr<httplib::ThreadPool> pool_;
  bool poolShutDown_ = false;
  std::unique_ptr<IdleConnections> idle_;  // declared after the pool: stopped before it
  std::atomic<uint64_t> bodiesInFlight_{0};
};

}  // namespace lucent
