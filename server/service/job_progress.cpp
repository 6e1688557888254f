#include "service/job_progress.h"

#include <algorithm>

#include "core/elapsed.h"

namespace lucent {
namespace {

const char* stageName(JobStage stage) {
  static constexpr const char* kNames[] = {"queued", "loading", "baking", "drawing", "encoding", "done"};
  return kNames[static_cast<int>(stage)];
}

}  // namespace

// A worker past its deadline runs on to its next check after the job was answered (504): what
// it reports then is not the job's stage.
void JobProgress::enter(JobStage stage) {
  const std::lock_guard lock(mutex_);
  if (stage_ != JobStage::Done) stage_ = stage;
}

void JobProgress::baking(const std::string& material, double fraction) {
  const std::lock_guard lock(mutex_);
  if (stage_ == JobStage::Done) return;
  stage_ = JobStage::Baking;
  material_ = material.substr(0, kMaxMaterialText);
  fraction_ = fraction;
}

void JobProgress::finish(int status) {
  const std::lock_guard lock(mutex_);
  stage_ = JobStage::Done;
  status_ = status;
  doneMs_ = msSince(start_);
}

nlohmann::json JobProgress::json() const {
  const std::lock_guard lock(mutex_);
  nlohmann::json out = {{"stage", stageName(stage_)}, {"elapsedMs", stage_ == JobStage::Done ? doneMs_ : msSince(start_)}};
  if (stage_ == JobStage::Baking) {
    out["material"] = material_;
    out["fraction"] = fraction_;
  }
  if (stage_ == JobStage::Done) out["status"] = status_;
  return out;
}

std::shared_ptr<JobProgress> JobBoard::open(const std::string& id) {
  auto job = std::make_shared<JobProgress>();
  const std::lock_guard lock(mutex_);
  jobs_.remove_if([&](const auto& entry) { return entry.first == id; });
  jobs_.emplace_front(id, job);
  if (jobs_.size() > kKeptJobs) jobs_.pop_back();
  return job;
}

std::shared_ptr<const JobProgress> JobBoard::find(const std::string& id) const {
  const std::lock_guard lock(mutex_);
  const auto it = std::find_if(jobs_.begin(), jobs_.end(), [&](const auto& entry) { return entry.first == id; });
  return it == jobs_.end() ? nullptr : it->second;
}

bool isJobId(const std::string& id) {
  const auto allowed = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
  };
  return !id.empty() && id.size() <= 64 && std::all_of(id.begin(), id.end(), allowed);
}

}  // namespace lucent
