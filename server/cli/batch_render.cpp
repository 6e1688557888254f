#include "cli/batch_render.h"

#include <chrono>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <unistd.h>
#include <nlohmann/json.hpp>

#include "cli/bake_progress.h"
#include "cli/command_line.h"
#include "cli/status_line.h"
#include "core/elapsed.h"
#include "image/image_output.h"
#include "pipeline/scene_render.h"

namespace lucent {
namespace {

using Clock = std::chrono::steady_clock;

// Scenes read and baked ahead of the one being drawn: enough to hide a load behind a frame,
// few enough that little is loaded for a render that may never come (a failing device). The
// models themselves stay in ModelFiles, a few more.
constexpr size_t kBakedAhead = 2;

// A job up to the frame: its request loaded and its output settled, its scene resolved and baked.
struct BakedJob {
  LoadedRequest request;
  std::string path;  // the image's file
  BakedScene baked;
  Warnings warnings;
  double loadMs = 0;
};

BakedJob bakeJob(const BatchJob& job, ModelFiles& models, ThicknessBakes& bakes, const ThicknessBakes::Progress& bakeProgress) {
  const auto start = Clock::now();
  BakedJob p;
  p.request = job.load(models, p.warnings, [&](OutputDescription& output) { p.path = settleJobOutput(job, output); });
  p.loadMs = msSince(start);
  p.baked = bakeScene(p.request.scene, p.request.model, bakes, Cancellation::none(), bakeProgress);
  return p;
}

// A job past its frame: where its image went, and what -v prints once it is written.
struct FinishedJob {
  std::string path;
  RenderStats stats;
  BakedScene baked;
  double loadMs = 0, encodeMs = 0;
  double metresAcross = 0;  // the model's bounding sphere in the world (model.metresPerUnit)
  std::string choices;      // modelChoices': its variants and animations, empty without
};

void printStats(const std::string& label, const FinishedJob& f) {
  const RenderStats& s = f.stats;
  std::fprintf(stderr,
               "lucent: debug: %sload %.2f ms, upload %.2f ms, shadows %.2f ms, gbuffer %.2f ms, lighting %.2f ms, post %.2f ms, "
               "readback %.2f ms, encode %.2f ms; lights %u, shadow maps %u (lights left unshadowed %u), tiles shaded %u, "
               "tiles with translucency %u, light-tile pairs after culling %u, translucency path %s, gpu scene %s, "
               "g-buffer %s, shadow maps %s, environment %s (%.2f ms of the upload), textures %.1f MiB decoded, %.1f MiB on the "
               "device\n",
               label.c_str(), f.loadMs, s.uploadMs, s.shadowMs, s.gbufferMs, s.lightingMs, s.postMs, s.readbackMs, f.encodeMs, s.lights,
               s.shadowViews, s.lightsLeftUnshadowed, s.tilesShaded, s.tilesTranslucent, s.lightTilePairs,
               s.translucencyPath ? "on" : "off", s.gpuSceneReused ? "reused" : "uploaded", s.gbufferReused ? "reused" : "drawn",
               s.shadowViews == 0 ? "none"
               : s.shadowsReused  ? "reused"
                                  : "drawn",
               s.environment, s.environmentMs, double(s.decodedTextureBytes) / (1 << 20), double(s.deviceTextureBytes) / (1 << 20));
  std::fprintf(stderr, "lucent: debug: %smodel %.4g m across (its bounding sphere, model.metresPerUnit applied)%s%s\n", label.c_str(),
               f.metresAcross, f.choices.empty() ? "" : "; ", f.choices.c_str());
  std::fprintf(stderr, "lucent: debug: %sbake %.2f ms, %zu materials needed a bake", label.c_str(), f.baked.ms, f.baked.needed);
  for (const MaterialBake& m : f.baked.bakes)
    std::fprintf(stderr, "; '%s' %s %s", m.name.c_str(), bake::modeName(m.result.mode), m.cacheHit ? "from the cache" : "baked");
  std::fprintf(stderr, "\n");
}

// What the user sees of a batch: a path on stdout per image written, the problems of each job
// that failed on stderr, a progress line on a terminal, and the exit status.
class BatchReport {
 public:
  BatchReport(size_t jobs, const BatchOptions& options) : jobs_(jobs), options_(options) {}

  void written(const BatchJob& job, const FinishedJob& finished) {
    line_.printAbove([&] {
      if (options_.verbose) printStats(prefix(job), finished);
      if (!finished.path.empty()) std::cout << finished.path << "\n";
    });
    if (finished.path.empty()) {
      ++kept_;
      record(job, job.output.path, "kept", "");
    } else {
      ++written_;
      record(job, finished.path, "written", "");
    }
    showProgress(job);
  }

  void failed(const BatchJob& job, const std::exception_ptr& error) {
    line_.printAbove([&] {
      try {
        std::rethrow_exception(error);
      } catch (const InputError& e) {
        std::string all;
        for (const Problem& p : e.problems()) {
          const std::string message = named(job, p.pointer.empty() ? "" : p.pointer + ": ") + p.message;
          std::cerr << "lucent: error: " << message << "\n";
          all += (all.empty() ? "" : "; ") + message;
        }
        ++invalid_;
        record(job, job.output.path, "invalid", all);
      } catch (const std::exception& e) {
        std::cerr << "lucent: failure: " << prefix(job) << e.what() << "\n";
        ++failed_;
        record(job, job.output.path, "failed", e.what());
      }
    });
    showProgress(job);
  }

  void warn(const BatchJob& job, const Warnings& warnings) {
    if (warnings.lines.empty()) return;
    line_.printAbove([&] {
      for (const std::string& line : warnings.lines) std::cerr << "lucent: warning: " << named(job, line) << "\n";
    });
  }

  // The summary line of a batch, its report, and the exit status.
  int finish(double ms) {
    line_.clear();
    if (jobs_ > 1 || !options_.summaryPrefix.empty())
      std::fprintf(stderr, "lucent: %s%zu of %zu images written in %.2f s, %zu failed\n", options_.summaryPrefix.c_str(), written_,
                   jobs_ - kept_, ms / 1000, invalid_ + failed_);
    if (!options_.reportPath.empty()) writeReport();
    return failed_ ? 1 : invalid_ ? 2 : 0;
  }

 private:
  // In a batch every message names its job; most that come from reading the input already do,
  // and a single render's messages are those of a render alone.
  std::string prefix(const BatchJob& job) const { return jobs_ > 1 ? job.label + ": " : ""; }
  std::string named(const BatchJob& job, const std::string& message) const {
    return message.rfind(job.label + ":", 0) == 0 ? message : prefix(job) + message;
  }
  void showProgress(const BatchJob& job) {
    if (options_.quiet || jobs_ < 2) return;  // the status line draws nothing off a terminal
    line_.show("lucent: " + std::to_string(written_ + kept_ + invalid_ + failed_) + "/" + std::to_string(jobs_) + ", " +
               std::to_string(invalid_ + failed_) + " failed: " + job.label);
  }

  void record(const BatchJob& job, const std::string& output, const char* status, const std::string& error) {
    nlohmann::json line = {{"job", job.label}, {"output", output}, {"status", status}};
    if (!error.empty()) line["error"] = error;
    report_ += line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
  }
  // To a temporary name, then renamed: a reader never sees half a report. A report that cannot
  // be written is said, and fails the batch as an image that cannot be written would.
  void writeReport() {
    const std::string temp = options_.reportPath + ".tmp-" + std::to_string(::getpid());
    std::ofstream(temp, std::ios::binary | std::ios::trunc) << report_;
    std::error_code ec;
    std::filesystem::rename(temp, options_.reportPath, ec);
    if (ec) {
      std::filesystem::remove(temp, ec);
      std::fprintf(stderr, "lucent: failure: cannot write the report %s\n", options_.reportPath.c_str());
      ++failed_;
    }
  }

  size_t jobs_;
  BatchOptions options_;
  StatusLine& line_ = StatusLine::ofStderr();
  size_t written_ = 0, kept_ = 0, invalid_ = 0, failed_ = 0;  // kept: a turntable's views held for one file, not images
  std::string report_;                                        // JSONL, a line a job
};

// The encode of the last frame drawn, on its own thread while the next is drawn.
class EncodeInFlight {
 public:
  void start(const BatchJob& job, RenderedFrame frame, const OutputDescription& output, FinishedJob finished) {
    job_ = &job;
    future_ = std::async(std::launch::async, [&write = job.write, frame = std::move(frame), output, f = std::move(finished)]() mutable {
      const auto start = Clock::now();
      f.stats = frame.stats;
      if (!write)
        writeImage(frame, output.encoding(), f.path);
      else if (!write(std::move(frame), output, f.path))
        f.path.clear();  // kept for the file a later job writes
      f.encodeMs = msSince(start);
      return std::move(f);
    });
  }
  // Waits for it and reports it; nothing when none is in flight.
  void finish(BatchReport& report) {
    if (!future_.valid()) return;
    try {
      report.written(*job_, future_.get());
    } catch (...) {
      report.failed(*job_, std::current_exception());
    }
  }

 private:
  const BatchJob* job_ = nullptr;
  std::future<FinishedJob> future_;
};

}  // namespace

std::string settleJobOutput(const BatchJob& job, OutputDescription& output, const std::string& where) {
  const std::optional<ImageFormat> asked = job.format ? job.format : output.format;
  if (job.output.stemOnly) {
    output.format = asked.value_or(ImageFormat::Png);
    return job.output.path + "." + formatName(*output.format);
  }
  const ImageFormat named = formatOfOutputName(job.output.path, where);
  if (asked && *asked != named)
    throw InputError(where.empty() ? job.output.path : where,
                     (where.empty() ? "" : "'" + job.output.path + "' ") + "is named as " + formatName(named) + " but " +
                         (job.format ? "--format" : "output.format") + " asks for " + formatName(*asked) + ": name it ." +
                         formatName(*asked) + ", or drop one");
  output.format = named;
  return job.output.path;
}

int renderBatch(const std::vector<BatchJob>& jobs, std::future<std::unique_ptr<Renderer>> startingRenderer, ThicknessBakes& bakes,
                const BatchOptions& options) {
  const auto start = Clock::now();
  BatchReport report(jobs.size(), options);
  ModelFiles models;
  BakeProgress bakeProgress(options.quiet);
  const auto bakeProgressOf = [&](const BatchJob& job) -> ThicknessBakes::Progress {  // a batch's bakes name their job
    return [&bakeProgress, prefix = jobs.size() > 1 ? job.label + ": " : ""](const std::string& material, double f) {
      bakeProgress(prefix + material, f);
    };
  };
  std::deque<std::future<BakedJob>> baking;
  size_t nextToBake = 0;
  const auto bakeAhead = [&] {
    for (; nextToBake < jobs.size() && baking.size() < kBakedAhead; ++nextToBake)
      baking.push_back(std::async(std::launch::async, bakeJob, std::cref(jobs[nextToBake]), std::ref(models), std::ref(bakes),
                                  bakeProgressOf(jobs[nextToBake])));
  };
  bakeAhead();
  const std::unique_ptr<Renderer> renderer = startingRenderer.get();  // no device: the whole command fails
  if (options.verbose) std::fprintf(stderr, "lucent: debug: rendering on %s\n", renderer->deviceName().c_str());
  EncodeInFlight encoding;
  for (const BatchJob& job : jobs) {
    std::future<BakedJob> next = std::move(baking.front());
    baking.pop_front();
    bakeAhead();
    try {
      BakedJob p = next.get();
      report.warn(job, p.warnings);
      RenderedFrame frame = renderer->render(p.baked.model, p.baked.scene, *p.request.sceneFiles);
      report.warn(job, frame.warnings);
      encoding.finish(report);
      const double loadMs = p.loadMs + p.baked.resolveMs;  // read before p.baked is moved
      encoding.start(job, std::move(frame), p.request.scene.output,
                     {p.path,
                      {},
                      std::move(p.baked),
                      loadMs,
                      0,
                      2 * p.request.model->bounds.radius * p.request.scene.metresPerUnit,
                      modelChoices(*p.request.model)});
    } catch (...) {
      encoding.finish(report);  // reported in order
      report.failed(job, std::current_exception());
    }
  }
  encoding.finish(report);
  int status = report.finish(msSince(start));
  if (renderer->validationMessageCount() > 0) {
    for (const std::string& m : renderer->validationMessages()) std::cerr << "lucent: vulkan validation: " << m << "\n";
    status = 1;
  }
  return status;
}

}  // namespace lucent
