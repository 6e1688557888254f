#include "serve_command.h"

#include <csignal>
#include <cstdio>
#include <iostream>
#include <thread>

#include <pthread.h>

#include "cache_dir.h"
#include "command_line.h"
#include "core/error.h"
#include "gpu/process_settings.h"
#include "http_server.h"
#include "number_text.h"

namespace lucent {
namespace {

std::string help(const ServerOptions& d) {
  const ServiceLimits& l = d.service.limits;
  std::string h = "usage: lucent serve [options]\nThe HTTP render service (docs/interfaces.md). Defaults in brackets.\n";
  auto line = [&](const std::string& flag, const std::string& what, const std::string& value) {
    h += "  " + flag + std::string(flag.size() < 26 ? 26 - flag.size() : 1, ' ') + what + " [" + value + "]\n";
  };
  line("--bind ADDR", "address to listen on", d.bind);
  line("--port N", "port; 0 picks a free one", std::to_string(d.port));
  line("--workers N", "concurrent renders", std::to_string(d.workers));
  line("--queue N", "requests waiting for a worker; more get 503", std::to_string(d.queue));
  line("--connections N", "HTTP connections served at once", std::to_string(d.connections));
  line("--header-timeout-ms N", "request line and headers (closed after)", std::to_string(d.connection.headerTimeout.count()));
  line("--body-timeout-ms N", "request body (closed after)", std::to_string(d.connection.bodyTimeout.count()));
  line("--cache-dir DIR", "bake and shader caches", "$LUCENT_CACHE_DIR, $XDG_CACHE_HOME/lucent");
  line("--max-body-bytes N", "request body (413 above)", std::to_string(l.maxBodyBytes));
  line("--max-pixels N", "output width x height", std::to_string(l.maxPixels));
  line("--max-triangles N", "triangles of a model", std::to_string(l.maxTriangles));
  line("--max-geometry-bytes N", "decoded geometry of a model", std::to_string(l.maxGeometryBytes));
  line("--max-texture-bytes N", "decoded texture bytes of a model", std::to_string(l.maxTextureBytes));
  line("--max-parts N", "multipart parts", std::to_string(l.maxParts));
  line("--max-json-depth N", "nesting of the scene JSON", std::to_string(l.maxJsonDepth));
  line("--deadline-ms N", "per request (504 after)", std::to_string(l.deadlineMs));
  line("--max-bake-rays N", "rays of one bake (413 above)", std::to_string(l.maxBakeRays));
  line("--model-cache-bytes N", "parsed models kept; 0: off", std::to_string(d.service.modelCacheBytes));
  line("--bake-cache-bytes N", "baked thickness kept on disk", std::to_string(d.service.bakeCacheBytes));
  return h;
}

ServerOptions parseServeArgs(const std::vector<std::string>& args, bool& showHelp) {
  ServerOptions o;
  ServiceLimits& l = o.service.limits;
  std::string cacheFlag;
  for (ArgumentCursor c(args); c.next();) {
    const std::string& a = c.argument();
    constexpr uint64_t kMax = 1ull << 50;
    if (a == "--bind")
      o.bind = c.value();
    else if (a == "--port")
      o.port = static_cast<int>(parseInteger(a, c.value(), 0, 65535));
    else if (a == "--workers")
      o.workers = parseInteger(a, c.value(), 1, 256);
    else if (a == "--queue")
      o.queue = parseInteger(a, c.value(), 0, 100000);
    else if (a == "--connections")
      o.connections = parseInteger(a, c.value(), 1, 4096);
    else if (a == "--header-timeout-ms")
      o.connection.headerTimeout = std::chrono::milliseconds(parseInteger(a, c.value(), 1, 3'600'000));
    else if (a == "--body-timeout-ms")
      o.connection.bodyTimeout = std::chrono::milliseconds(parseInteger(a, c.value(), 1, 3'600'000));
    else if (a == "--cache-dir")
      cacheFlag = c.value();
    else if (a == "--max-body-bytes")
      l.maxBodyBytes = parseInteger(a, c.value(), 1, kMax);
    else if (a == "--max-pixels")
      l.maxPixels = static_cast<int64_t>(parseInteger(a, c.value(), 1, kMax));
    else if (a == "--max-triangles")
      l.maxTriangles = parseInteger(a, c.value(), 1, kMax);
    else if (a == "--max-geometry-bytes")
      l.maxGeometryBytes = parseInteger(a, c.value(), 1, kMax);
    else if (a == "--max-texture-bytes")
      l.maxTextureBytes = parseInteger(a, c.value(), 1, kMax);
    else if (a == "--max-parts")
      l.maxParts = parseInteger(a, c.value(), 1, 1000000);
    else if (a == "--max-json-depth")
      l.maxJsonDepth = static_cast<int>(parseInteger(a, c.value(), 1, 10000));
    else if (a == "--deadline-ms")
      l.deadlineMs = static_cast<int>(parseInteger(a, c.value(), 1, 86'400'000));
    else if (a == "--max-bake-rays")
      l.maxBakeRays = parseInteger(a, c.value(), 1, kMax);
    else if (a == "--model-cache-bytes")
      o.service.modelCacheBytes = parseInteger(a, c.value(), 0, kMax);
    else if (a == "--bake-cache-bytes")
      o.service.bakeCacheBytes = parseInteger(a, c.value(), 0, kMax);
    else if (a == "-h" || a == "--help")
      showHelp = true;
    else
      throw InputError(a, "unknown option");
  }
  o.service.cacheDir = cacheDirectory(cacheFlag);
  o.service.validation = validationFromEnvironment();
  return o;
}

}  // namespace

int serveCommand(const std::vector<std::string>& args) {
  bool showHelp = false;
  const ServerOptions options = parseServeArgs(args, showHelp);
  if (showHelp) {
    std::cout << help(ServerOptions{});
    return 0;
  }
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
