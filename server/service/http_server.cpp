#include "service/http_server.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <future>
#include <iostream>
#include <regex>
#include <set>
#include <sstream>
#include <vector>

#include <httplib.h>
#include <nlohmann/json.hpp>

#include "core/invariant.h"
#include "preview_page.h"
#include "scene/scene_description.h"
#include "service/api_description.h"
#include "service/job_progress.h"
#include "service/problem.h"
#include "service/service_request.h"

namespace lucent {
namespace {

using Clock = std::chrono::steady_clock;

// The request header that names a job for GET /v1/jobs/{id}.
constexpr const char* kJobHeader = "X-Lucent-Job";

void sendProblem(httplib::Response& res, const HttpProblem& p) {
  res.status = p.status;
  for (const auto& [name, value] : p.headers) res.set_header(name, value);
  res.set_content(problemJson(p), "application/problem+json");
}

std::string serverTiming(const std::vector<std::pair<std::string, double>>& timings) {
  std::ostringstream o;
  o.precision(3);
  o << std::fixed;
  for (size_t i = 0; i < timings.size(); ++i) o << (i ? ", " : "") << timings[i].first << ";dur=" << timings[i].second;
  return o.str();
}

std::string cacheHeader(const std::map<std::string, std::string>& cache) {
  std::string out;
  for (const auto& [name, state] : cache) out += (out.empty() ? "" : ", ") + name + "=" + state;
  return out;
}

// "a;dur=1.5, b;dur=2" -> {"a": 1.5, "b": 2}; "x=hit, y=miss" -> {"x": "hit", "y": "miss"}
nlohmann::json headerObject(const std::string& header, char assign) {
  nlohmann::json out = nlohmann::json::object();
  std::stringstream items(header);
  std::string item;
  while (std::getline(items, item, ',')) {
    const size_t start = item.find_first_not_of(' ');
    if (start == std::string::npos) continue;
    item = item.substr(start);
    const size_t at = item.find(assign);
    if (at == std::string::npos) continue;
    const std::string name = item.substr(0, at), value = item.substr(at + (assign == ';' ? 5 : 1));
    if (assign == ';')
      out[name] = std::atof(value.c_str());
    else
      out[name] = value;
  }
  return out;
}

uint64_t bodyBytes(const httplib::Request& req) { return std::strtoull(req.get_header_value("Content-Length").c_str(), nullptr, 10); }

// A body the service will not read, refused from its headers: the service reads a body only
// by its Content-Length (cpp-httplib 0.11 reads a chunked body, or one without a length, with
// no bound: CVE-2025-46728), of at most `maxBodyBytes`, and with its Content-Type.
std::optional<HttpProblem> refusedBody(const httplib::Request& req, uint64_t maxBodyBytes) {
  const bool hasBody = req.has_header("Content-Length") && bodyBytes(req) > 0;
  if (req.has_header("Transfer-Encoding") || (!req.has_header("Content-Length") && req.method != "GET" && req.method != "HEAD"))
    return problem(411, "a request body is sent with a Content-Length (not chunked), and a request without one says Content-Length: 0");
  if (bodyBytes(req) > maxBodyBytes)
    return problem(413, "the request body is " + std::to_string(bodyBytes(req)) + " bytes; this service accepts at most " +
                            std::to_string(maxBodyBytes) + " (--max-body-bytes)");
  if (hasBody && !req.has_header("Content-Type"))
    return problem(415, "a request body needs a Content-Type: multipart/form-data, application/json or model/gltf-binary");
  return std::nullopt;
}

}  // namespace

struct HttpServer::Impl {
  explicit Impl(const ServerOptions& o)
      : options(o),
        service([&] {
          ServiceOptions s = o.service;
          s.renderers = std::max<size_t>(o.workers, 1);
          return s;
        }()),
        pool(std::max<size_t>(o.workers, 1), o.queue),
        // A connection holds an HTTP thread while it sends its request (at most the header and
        // body timeouts) and while it waits for a worker: at least enough threads for every
        // worker, every queued request and a margin to answer 503, health and metrics.
        http(o.connection, std::max(o.connections, o.workers + o.queue + 16)) {
    http.set_payload_max_length(options.service.limits.maxBodyBytes);
    routes();
  }

  void routes();
  // What a job does on its worker, from the request parsed on the HTTP thread.
  using Work = std::function<ServiceResponse(RenderService& service, const Cancellation& cancel, JobProgress& progress)>;
  // Parses the request with `parse` (which returns the Work); runs the Work on a worker by the
  // request's deadline and answers its response or its problem. A request with an X-Lucent-Job
  // header is followed on `jobs` under that name (job_progress.h).
  void job(const httplib::Request& req, httplib::Response& res, const std::function<Work(const httplib::Request&)>& parse);
  // Runs `task` on a worker by `deadline`, telling `progress`, and answers with what it gives.
  void runOnWorker(const Work& task, Clock::time_point deadline, httplib::Response& res, const std::shared_ptr<JobProgress>& progress);
  void log(const httplib::Request& req, const httplib::Response& res);
  // Registers a route at `path` as the API description writes it (schemas/openapi.json), whose
  // {parameter}s match a name of letters, digits, '_', '.' and '-' (req.matches[1], ...).
  void get(const std::string& path, httplib::Server::Handler handler) { http.Get(route("get", path), std::move(handler)); }
  void post(const std::string& path, httplib::Server::Handler handler) { http.Post(route("post", path), std::move(handler)); }
  std::string route(const std::string& method, const std::string& path) {
    LUCENT_CHECK(describesRoute(method, path), "schemas/openapi.json describes " + method + " " + path);
    const std::string pattern = std::regex_replace(path, std::regex(R"(\{[a-z]+\})"), "([A-Za-z0-9_.-]+)");
    if (pattern == path)
      plainPaths.insert(path);
    else
      templatedPaths.push_back({path, std::regex(pattern)});
    return pattern;
  }
  // The route a request is counted under in /metrics, on every request: the path of the route
  // that answers it ("/samples/{name}"), else one label, so that requests for made-up paths
  // cannot grow the series without bound. A path without parameters is a lookup; only the rest
  // are matched against the templated routes.
  std::string routeLabel(const std::string& path) const {
    if (plainPaths.count(path)) return path;
    for (const auto& [described, pattern] : templatedPaths)
      if (std::regex_match(path, pattern)) return described;
    return "unrouted";
  }

  ServerOptions options;
  RenderService service;
  WorkerPool pool;
  JobBoard jobs;
  DeadlineServer http;
  std::set<std::string> plainPaths;                                // routes without parameters
  std::vector<std::pair<std::string, std::regex>> templatedPaths;  // as described, and the pattern they register
  std::atomic<uint64_t> nextId{1};
};

void HttpServer::Impl::job(const httplib::Request& req, httplib::Response& res, const std::function<Work(const httplib::Request&)>& parse) {
  const auto deadline = Clock::now() + std::chrono::milliseconds(options.service.limits.deadlineMs);
  const std::string jobId = req.get_header_value(kJobHeader);
  if (req.has_header(kJobHeader) && !isJobId(jobId))
    return sendProblem(res, problem(400, std::string(kJobHeader) + ": a job's name is 1 to 64 letters, digits, '-' or '_'"));
  Work task;
  try {
    task = parse(req);
  } catch (const InputError& e) {
    return sendProblem(res, problemFrom(e));
  } catch (const HttpProblem& p) {
    return sendProblem(res, p);
  }
  // Followed from here, once the request is parsed: one that cannot be takes no place on the board.
  const std::shared_ptr<JobProgress> progress = req.has_header(kJobHeader) ? jobs.open(jobId) : std::make_shared<JobProgress>();
  struct Finish {  // however the job ends
    JobProgress& progress;
    const httplib::Response& res;
    ~Finish() { progress.finish(res.status == -1 ? 200 : res.status); }  // -1: content set, which cpp-httplib sends as 200
  } finish{*progress, res};
  runOnWorker(task, deadline, res, progress);
}

void HttpServer::Impl::runOnWorker(const Work& task, Clock::time_point deadline, httplib::Response& res,
                                   const std::shared_ptr<JobProgress>& progress) {
  auto result = std::make_shared<std::promise<ServiceResponse>>();
  std::future<ServiceResponse> done = result->get_future();
  auto work = std::make_shared<WorkerPool::Job>(deadline);
  work->run = [this, task, result, progress, job = work.get()]() -> std::function<void()> {
    ++service.metrics().inFlight;
    std::function<void()> handOver;
    try {
      auto response = std::make_shared<ServiceResponse>(task(service, job->cancel, *progress));
      handOver = [result, response] { result->set_value(std::move(*response)); };
    } catch (...) {
      handOver = [result, error = std::current_exception()] { result->set_exception(error); };
    }
    --service.metrics().inFlight;
    return handOver;
  };
  if (!pool.trySubmit(work)) {
    HttpProblem p = problem(503, "every render worker is busy and the queue is full; retry shortly");
    p.headers["Retry-After"] = "1";
    return sendProblem(res, p);
  }
  const auto pastDeadline = [&] {
    sendProblem(res,
                problem(504, "the request took longer than the deadline of " + std::to_string(options.service.limits.deadlineMs) + " ms"));
  };
  if (done.wait_until(deadline) == std::future_status::timeout) {
    pool.withdraw(work);  // out of the queue if still there; stopped at its next check if running
    return pastDeadline();
  }
  try {
    ServiceResponse r = done.get();
    res.set_header("Server-Timing", serverTiming(r.timings));
    res.set_header("X-Lucent-Cache", cacheHeader(r.cache));
    res.set_content(std::string(r.body.begin(), r.body.end()), r.contentType);
  } catch (const InputError& e) {
    sendProblem(res, problemFrom(e));
  } catch (const HttpProblem& p) {
    sendProblem(res, p);
  } catch (const Cancelled&) {  // the work saw the deadline a moment before this thread did
    pastDeadline();
  } catch (const std::exception& e) {
    sendProblem(res, problem(500, std::string("internal error: ") + e.what()));
  }
}

void HttpServer::Impl::log(const httplib::Request& req, const httplib::Response& res) {
  nlohmann::json line = {{"id", res.get_header_value("X-Request-Id")},
                         {"method", req.method},
                         {"route", req.path},
                         {"status", res.status},
                         {"bytesIn", req.has_header("Content-Length") ? bodyBytes(req) : req.body.size()},
                         {"bytesOut", res.body.size()}};
  if (res.has_header("Server-Timing")) line["ms"] = headerObject(res.get_header_value("Server-Timing"), ';');
  if (res.has_header("X-Lucent-Cache")) line["cache"] = headerObject(res.get_header_value("X-Lucent-Cache"), '=');
  std::fprintf(stderr, "%s\n", line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
}

void HttpServer::Impl::routes() {
  // Runs before a body is read: a request refused here has its body left unread, so its
  // connection closes after the answer.
  http.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    res.set_header("X-Request-Id", std::to_string(nextId++));
    addResponseHeaders(res);
    std::optional<HttpProblem> refused = refusedByBrowserPolicy(req, options.browser);
    if (!refused) refused = refusedBody(req, options.service.limits.maxBodyBytes);
    if (!refused && !http.reserveBody(bodyBytes(req))) {
      refused = problem(503, "the service is reading as many request bodies as it holds at once (--max-bodies-bytes); retry shortly");
      refused->headers["Retry-After"] = "1";
    }
    if (!refused) return httplib::Server::HandlerResponse::Unhandled;
    sendProblem(res, *refused);
    res.set_header("Connection", "close");
    http.closeAfterResponse();
    return httplib::Server::HandlerResponse::Handled;
  });
  http.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return;
    const std::string detail = res.status == 413   ? "the request body is larger than this service accepts"
                               : res.status == 404 ? "no route " + req.method + " " + req.path
                               : res.status == 400 ? "the request could not be parsed (malformed HTTP or multipart body, or "
                                                     "more than 1024 parts)"
                                                   : std::string(statusTitle(res.status));
    sendProblem(res, problem(res.status, detail));
  });
  http.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr e) {
    std::string what = "unknown";
    try {
      std::rethrow_exception(e);
    } catch (const std::exception& x) {
      what = x.what();
    } catch (...) {
    }
    sendProblem(res, problem(500, "internal error: " + what));
  });
  // Counted before the response is written (the logger runs after): a client that has its
  // answer finds it in /metrics.
  http.set_post_routing_handler(
      [this](const httplib::Request& req, httplib::Response& res) { service.metrics().countRequest(routeLabel(req.path), res.status); });
  http.set_logger([this](const httplib::Request& req, const httplib::Response& res) { log(req, res); });

  // The request is parsed on the HTTP thread, the work done on a worker.
  const auto& limits = options.service.limits;
  auto sceneJob = [limits](ServiceResponse (RenderService::*run)(const ServiceRequest&, const Cancellation&, JobProgress&)) {
    return [limits, run](const httplib::Request& req) -> Work {
      auto request = std::make_shared<ServiceRequest>(serviceRequestFrom(req, limits));
      return [request, run](RenderService& s, const Cancellation& cancel, JobProgress& progress) {
        return (s.*run)(*request, cancel, progress);
      };
    };
  };
  post("/v1/render",
       [this, parse = sceneJob(&RenderService::render)](const httplib::Request& req, httplib::Response& res) { job(req, res, parse); });
  post("/v1/bake",
       [this, parse = sceneJob(&RenderService::bake)](const httplib::Request& req, httplib::Response& res) { job(req, res, parse); });
  post("/v1/models", [this, limits](const httplib::Request& req, httplib::Response& res) {
    job(req, res, [limits](const httplib::Request& r) -> Work {
      auto upload = std::make_shared<const StoredModel>(modelUploadFrom(r, limits));
      return
          [upload](RenderService& s, const Cancellation& cancel, JobProgress& progress) { return s.storeModel(upload, cancel, progress); };
    });
  });
  get("/", [policy = pageSecurityPolicy(previewPage())](const httplib::Request&, httplib::Response& res) {
    res.set_header("Content-Security-Policy", policy);
    res.set_header("X-Frame-Options", "DENY");
    res.set_content(previewPage(), "text/html; charset=utf-8");
  });
  get("/samples/{name}", [](const httplib::Request& req, httplib::Response& res) {
    const std::string_view sample = previewSample(req.matches[1]);
    if (sample.empty()) return sendProblem(res, problem(404, "no sample model " + std::string(req.matches[1])));
    res.set_content(std::string(sample), "model/gltf-binary");
  });
  get("/v1/jobs/{id}", [this](const httplib::Request& req, httplib::Response& res) {
    const std::shared_ptr<const JobProgress> progress = jobs.find(req.matches[1]);
    if (!progress)
      return sendProblem(res, problem(404, "no job " + std::string(req.matches[1]) + ": none was sent with that " + kJobHeader +
                                               ", or it is older than the last " + std::to_string(JobBoard::kKeptJobs)));
    res.set_header("Cache-Control", "no-store");
    res.set_content(progress->json().dump(), "application/json");
  });
  get("/v1/schema", [](const httplib::Request&, httplib::Response& res) { res.set_content(sceneSchemaText(), "application/schema+json"); });
  get("/v1/openapi.json", [](const httplib::Request&, httplib::Response& res) {
    res.set_content(apiDescriptionText(), "application/vnd.oai.openapi+json;version=3.1");
  });
  get("/healthz", [](const httplib::Request&, httplib::Response& res) { res.set_content("{\"status\":\"ok\"}", "application/json"); });
  get("/readyz", [this](const httplib::Request&, httplib::Response& res) {
    const bool stuck = pool.allStuck(stuckAfter(options));
    if (stuck || pool.full()) {
      HttpProblem p =
          problem(503, stuck ? "every render worker has been on one job for longer than the deadline" : "the render queue is full");
      p.headers["Retry-After"] = "1";
      return sendProblem(res, p);
    }
    res.set_content("{\"status\":\"ready\"}", "application/json");
  });
  get("/metrics", [this](const httplib::Request&, httplib::Response& res) {
    res.set_content(service.metrics().prometheus(pool.queued()), "text/plain; version=0.0.4");
  });
}

HttpServer::HttpServer(const ServerOptions& options) : impl_(std::make_unique<Impl>(options)) {}
HttpServer::~HttpServer() = default;

int HttpServer::bind() {
  Impl& i = *impl_;
  const int port = i.options.port == 0 ? i.http.bind_to_any_port(i.options.bind)
                                       : (i.http.bind_to_port(i.options.bind, i.options.port) ? i.options.port : -1);
  if (port < 0) throw std::runtime_error("cannot listen on " + i.options.bind + ":" + std::to_string(i.options.port));
  i.http.widenAcceptQueue();
  return port;
}

void HttpServer::serve() { impl_->http.listen_after_bind(); }

void HttpServer::stop() {
  impl_->http.stop();
  impl_->pool.shutdown();
}

}  // namespace lucent
