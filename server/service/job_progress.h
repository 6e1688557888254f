#pragma once
// How far a job has come, for a client that names its request with an X-Lucent-Job header and
// asks GET /v1/jobs/{id} while it waits (interfaces.md "Progress"): the preview page shows a
// bake's progress and the first render's stages this way.
//
// Polled, not pushed: a server-sent event stream would hold one of the HTTP threads (a bounded
// set: workers + queue + a margin kept for 503s, health and metrics) for the whole job, and a
// proxy or the idle-connection guard may close it; a poll is a short request on any connection,
// answered from memory, and the page already polls nothing else while a job runs.
#include <chrono>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

namespace lucent {

enum class JobStage { Queued, Loading, Baking, Drawing, Encoding, Done };

// One job's stage, written by its worker (and the baker's threads), read by the HTTP threads.
class JobProgress {
 public:
  void enter(JobStage stage);
  // Baking `material` ("'skin'", its first kMaxMaterialText characters kept), `fraction` of its rays cast.
  void baking(const std::string& material, double fraction);
  // Done, answered with HTTP `status`: the stage no longer changes, nor the time.
  void finish(int status);
  // {"stage": "queued"|"loading"|"baking"|"drawing"|"encoding"|"done", "elapsedMs", and
  // "material" and "fraction" while baking, "status" when done}.
  nlohmann::json json() const;

  // The progress of a job no client follows (no X-Lucent-Job): written, never read.
  static JobProgress& untracked() {
    thread_local JobProgress nobody;
    return nobody;
  }

 private:
  using Clock = std::chrono::steady_clock;
  static constexpr size_t kMaxMaterialText = 256;
  mutable std::mutex mutex_;
  const Clock::time_point start_ = Clock::now();
  JobStage stage_ = JobStage::Queued;
  std::string material_;
  double fraction_ = 0;
  int status_ = 0;
  double doneMs_ = 0;
};

// The jobs their clients named, the latest kKeptJobs: a job is kept after it ends, so that a
// poll that comes after the answer still reads how it ended.
class JobBoard {
 public:
  static constexpr size_t kKeptJobs = 1024;
  // A new job named `id`, in place of an older one of that name.
  std::shared_ptr<JobProgress> open(const std::string& id);
  std::shared_ptr<const JobProgress> find(const std::string& id) const;

 private:
  mutable std::mutex mutex_;
  std::list<std::pair<std::string, std::shared_ptr<JobProgress>>> jobs_;  // latest first
};

// Whether `id` may name a job: 1 to 64 letters, digits, '-' and '_'.
bool isJobId(const std::string& id);

}  // namespace lucent
