#pragma once
// WorkerPool: a fixed set of threads and a bounded queue in front of them. A job that
// finds the queue full is refused at once (the caller answers 503); a job cancelled (past
// its deadline, or its caller gave up) before a worker took it is dropped unrun, and one
// cancelled while it runs stops at its next Cancellation::check().
#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "core/cancellation.h"

namespace lucent {

class WorkerPool {
 public:
  using Clock = std::chrono::steady_clock;

  struct Job {
    explicit Job(Clock::time_point deadline) : cancel(deadline) {}
    // Does the work and returns how to hand its result over. The pool marks the worker free
    // before it hands over, so a client that sends its next request the moment it has an
    // answer finds the worker free, never a 503.
    std::function<std::function<void()>()> run;
    Cancellation cancel;  // the work checks it; fires at the deadline by itself
  };

  WorkerPool(size_t workers, size_t queueCapacity) : capacity_(queueCapacity), busySince_(workers) {
    for (size_t i = 0; i < workers; ++i) threads_.emplace_back([this, i] { work(i); });
  }
  ~WorkerPool() { shutdown(); }

  // False when every worker is busy and the queue is full.
  bool trySubmit(const std::shared_ptr<Job>& job) {
    std::lock_guard lock(mutex_);
    if (stopping_ || queue_.size() >= capacity_ + free()) return false;
    queue_.push_back(job);
    ready_.notify_one();
    return true;
  }

  // A job whose caller has given up (answered 504) leaves the queue at once, so that its place
  // is free for the next request; one a worker has taken already stops at its next check.
  void withdraw(const std::shared_ptr<Job>& job) {
    job->cancel.cancel();
    std::lock_guard lock(mutex_);
    std::erase(queue_, job);
  }

  // Jobs waiting for a worker.
  size_t queued() const {
    std::lock_guard lock(mutex_);
    return queue_.size();
  }
  bool full() const {
    std::lock_guard lock(mutex_);
    return queue_.size() >= capacity_ + free();
  }
  // Whether every worker has been on one job for longer than `limit`: a job that ignores its
  // cancellation, so the service can take no work however short the queue.
  bool allStuck(Clock::duration limit) const {
    std::lock_guard lock(mutex_);
    const auto now = Clock::now();
    for (const std::optional<Clock::time_point>& since : busySince_)
      if (!since || now - *since <= limit) return false;
    return true;
  }

  // Runs what is queued, then joins the workers.
  void shutdown() {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    ready_.notify_all();
    for (std::thread& t : threads_)
      if (t.joinable()) t.join();
  }

 private:
  // Workers without a job, with the mutex held. A job for one does not count as queued.
  size_t free() const { return std::count(busySince_.begin(), busySince_.end(), std::nullopt); }

  void work(size_t worker) {
    for (;;) {
      std::shared_ptr<Job> job;
      {
        std::unique_lock lock(mutex_);
        ready_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
        if (queue_.empty()) return;
        job = std::move(queue_.front());
        queue_.pop_front();
        busySince_[worker] = Clock::now();
      }
      std::function<void()> handOver = job->cancel.cancelled() ? std::function<void()>() : job->run();
      {
        std::lock_guard lock(mutex_);
        busySince_[worker].reset();
      }
      if (handOver) handOver();
    }
  }

  size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::shared_ptr<Job>> queue_;
  std::vector<std::thread> threads_;
  std::vector<std::optional<Clock::time_point>> busySince_;  // per worker: when its job started; empty while free
  bool stopping_ = false;
};

}  // namespace lucent
