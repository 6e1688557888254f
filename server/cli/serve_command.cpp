#include "cli/serve_command.h"

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <optional>
#include <thread>

#include <pthread.h>
#include <sys/resource.h>

#include "cli/cache_dir.h"
#include "cli/command_line.h"
#include "core/error.h"
#include "gpu/process_settings.h"
#include "service/http_server.h"

namespace lucent {
namespace {

// `lucent serve`'s options, each with its range and its default (shown by --help), or nullopt
// when --help was answered. limits.md lists the same limits.
std::optional<ServerOptions> parseServeArgs(const std::vector<std::string>& args) {
  CLI::App app("The HTTP render service (docs/interfaces.md). Each option shows its default after '='; limits.md lists the limits.",
               "serve");
  ServerOptions o;
  ServiceLimits& l = o.service.limits;
  constexpr uint64_t kMax = 1ull << 50;
  const auto number = [&](const char* flag, auto& value, const char* what, uint64_t lo, uint64_t hi) {
    using T = std::decay_t<decltype(value)>;
    app.add_option(flag, value, what)->check(CLI::Range(static_cast<T>(lo), static_cast<T>(hi)))->capture_default_str();
  };
  app.add_option("--bind", o.bind, "address to listen on")->capture_default_str();
  addDeviceOption(app, o.service.device);
  app.add_option("--allowed-host", o.browser.allowedHosts,
                 "a Host name requests may be sent to, besides IP literals and localhost (repeatable; '*': any); others get 421");
  number("--port", o.port, "port; 0 picks a free one", 0, 65535);
  number("--workers", o.workers, "concurrent renders", 1, 256);
  number("--queue", o.queue, "requests waiting for a worker; more get 503", 0, 100000);
  number("--connections", o.connections, "HTTP connections served at once", 1, 4096);
  int64_t headerMs = o.connection.headerTimeout.count(), bodyMs = o.connection.bodyTimeout.count();
  number("--header-timeout-ms", headerMs, "request line and headers (closed after)", 1, 3'600'000);
  number("--body-timeout-ms", bodyMs, "request body (closed after)", 1, 3'600'000);
  std::string cacheFlag;
  app.add_option("--cache-dir", cacheFlag, "bake and shader caches [$LUCENT_CACHE_DIR, $XDG_CACHE_HOME/lucent]");
  number("--max-body-bytes", l.maxBodyBytes, "request body (413 above)", 1, kMax);
  number("--max-bodies-bytes", o.connection.bodiesInFlightBytes, "request bodies being read at once (503 above; one is always read)", 1,
         kMax);
  number("--max-pixels", l.maxPixels, "output width x height", 1, kMax);
  number("--max-triangles", l.maxTriangles, "triangles of a model", 1, kMax);
  number("--max-geometry-bytes", l.maxGeometryBytes, "decoded geometry of a model", 1, kMax);
  number("--max-texture-bytes", l.maxTextureBytes, "decoded texture bytes of a model", 1, kMax);
  number("--max-parts", l.maxParts, "multipart parts", 1, 1000000);
  number("--max-json-depth", l.maxJsonDepth, "nesting of the scene JSON", 1, 10000);
  number("--deadline-ms", l.deadlineMs, "per request (504 after)", 1, 86'400'000);
  number("--max-bake-rays", l.maxBakeRays, "rays of one bake (413 above)", 1, kMax);
  number("--model-cache-bytes", o.service.modelCacheBytes, "parsed models kept; 0: off", 0, kMax);
  app.add_option("--bake-redis", o.service.bakeRedis,
                 "HOST:PORT of a Redis holding a bake cache the replicas share (checked after the disk cache; best effort)");
  number("--model-store-bytes", o.service.modelStoreBytes, "uploaded models kept for renders by id (POST /v1/models); 0: off", 0, kMax);
  number("--bake-cache-bytes", o.service.bakeCacheBytes, "baked thickness kept on disk", 0, kMax);
  if (parseArguments(app, args)) return std::nullopt;
  o.connection.headerTimeout = std::chrono::milliseconds(headerMs);
  o.connection.bodyTimeout = std::chrono::milliseconds(bodyMs);
  o.service.cacheDir = cacheDirectory(cacheFlag);
  o.service.validation = validationFromEnvironment();
  return o;
}

// Every connection is a file descriptor, idle ones too: the soft limit is raised to the hard one
// (Debian's soft default of 1024 is below the 4096 idle connections held), and the idle
// connections held stay below it by a margin for the serving threads' connections, the
// caches' files and the device's.
size_t idleConnectionsWithinFileLimit(const ServerOptions& o) {
  rlimit files{};
  if (getrlimit(RLIMIT_NOFILE, &files) != 0) return o.connection.idleConnections;
  if (files.rlim_cur < files.rlim_max) {
    files.rlim_cur = files.rlim_max;
    setrlimit(RLIMIT_NOFILE, &files);
    getrlimit(RLIMIT_NOFILE, &files);
  }
  const uint64_t reserve = o.connections + o.workers + o.queue + 256;
  return files.rlim_cur > reserve + 64 ? std::min<uint64_t>(o.connection.idleConnections, files.rlim_cur - reserve) : 64;
}

}  // namespace

int serveCommand(const std::vector<std::string>& args) {
  std::optional<ServerOptions> parsed = parseServeArgs(args);
  if (!parsed) return 0;
  parsed->connection.idleConnections = idleConnectionsWithinFileLimit(*parsed);
  const ServerOptions& options = *parsed;
  // SIGTERM and SIGINT are taken by sigwait below, never by a handler: block them before
  // any thread starts, so every thread inherits the mask.
  sigset_t stopSignals;
  sigemptyset(&stopSignals);
  sigaddset(&stopSignals, SIGTERM);
  sigaddset(&stopSignals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &stopSignals, nullptr);

  useMesaShaderCache(options.service.cacheDir + "/mesa");  // before the first thread and device
  HttpServer server(options);
  const int port = server.bind();
  std::printf("lucent serve: listening on http://%s:%d\n", options.bind.c_str(), port);
  std::fflush(stdout);
  std::thread serving([&] { server.serve(); });
  int signal = 0;
  sigwait(&stopSignals, &signal);
  std::fprintf(stderr, "lucent serve: %s: finishing the requests in flight\n", signal == SIGTERM ? "SIGTERM" : "SIGINT");
  // Every job in flight or queued ends by its deadline (Cancellation); one that ignores it
  // must not keep the process alive: past the deadline and a grace, exit without it.
  std::thread watchdog([grace = stuckAfter(options)] {
    std::this_thread::sleep_for(grace);
    std::fprintf(stderr, "lucent serve: a job outlived the deadline; exiting without it\n");
    std::_Exit(1);
  });
  watchdog.detach();
  server.stop();
  serving.join();
  std::fprintf(stderr, "lucent serve: stopped\n");
  return 0;
}

}  // namespace lucent
