#pragma once
// HttpServer: the routes of interfaces.md on cpp-httplib, in front of a RenderService.
// Every error is application/problem+json; renders go through a fixed worker pool with a
// bounded queue (503 with Retry-After when it is full, 504 past the deadline); one JSON log
// line per request on stderr; SIGTERM or SIGINT stops accepting, finishes what is in
// flight, and returns.
#include <atomic>
#include <memory>
#include <string>

#include "service/browser_policy.h"
#include "service/deadline_server.h"
#include "service/render_service.h"
#include "service/worker_pool.h"

namespace lucent {

struct ServerOptions {
  std::string bind = "127.0.0.1";
  int port = 8080;  // 0: any free port
  size_t workers = 2, queue = 8;
  size_t connections = 128;  // HTTP threads: connections served at once (slow ones included)
  ConnectionLimits connection;
  BrowserPolicy browser;
  ServiceOptions service;
};

// How long a worker may stay on one job before it counts as stuck (/readyz) and before SIGTERM
// stops waiting for it: the request deadline and a grace of 2 s.
inline std::chrono::milliseconds stuckAfter(const ServerOptions& o) {
  return std::chrono::milliseconds(o.service.limits.deadlineMs) + std::chrono::seconds(2);
}

class HttpServer {
 public:
  explicit HttpServer(const ServerOptions& options);
  ~HttpServer();

  int bind();    // the port bound; throws if it cannot
  void serve();  // until stop()
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lucent
