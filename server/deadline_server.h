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
// Why cpp-httplib still: its protected `process_request(Stream&)` lets a subclass own the
// socket stream, which is all the deadlines need; an event-driven server (Boost.Beast) would
// hold no thread per slow connection, but would replace the request, multipart and response
// code this service has tested.
#include <atomic>
#include <chrono>
#include <cstdint>

#include <httplib.h>

namespace lucent {

struct ConnectionLimits {
  // Bodies being read at once, by the bytes each announces (the most one may be, when chunked):
  // a request past it is refused before its body is read. One body is always admitted.
  uint64_t bodiesInFlightBytes = 256ull << 20;
  std::chrono::milliseconds headerTimeout{5'000};
  std::chrono::milliseconds bodyTimeout{30'000};
  std::chrono::milliseconds keepAliveTimeout{5'000};  // idle between two requests of a connection
  std::chrono::milliseconds writeTimeout{30'000};     // a response the client does not read
};

class DeadlineServer : public httplib::Server {
 public:
  explicit DeadlineServer(const ConnectionLimits& limits) : limits_(limits) {}

  // For the request being handled on the calling thread (from a pre-routing handler, before its
  // body is read): holds `bytes` of the bodies-in-flight budget until its response is written;
  // false, holding nothing, when the budget cannot take them.
  bool reserveBody(uint64_t bytes);
  // The connection closes after this response: the request's body was left unread.
  void closeAfterResponse();
  uint64_t bodiesInFlight() const { return bodiesInFlight_; }

 private:
  // What the request on a connection's thread holds of the server.
  struct RequestTicket {
    uint64_t reservedBytes = 0;
    bool close = false;
  };
  static thread_local RequestTicket* ticket_;

  // httplib calls this (virtually) on a pool thread for every accepted connection.
  bool process_and_close_socket(socket_t sock) override;
  // Whether the next request's first byte arrives within the keep-alive timeout.
  bool awaitRequest(socket_t sock) const;

  ConnectionLimits limits_;
  std::atomic<uint64_t> bodiesInFlight_{0};
};

}  // namespace lucent
