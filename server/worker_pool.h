#pragma once
// WorkerPool: a fixed set of threads and a bounded queue in front of them. A job that
// finds the queue full is refused at once (the caller answers 503); a job whose caller
// gave up (past its deadline) before a worker took it is dropped unrun.
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace lucent {

class WorkerPool {
 public:
  struct Job {
    std::function<void()> run;
    std::atomic<bool> abandoned{false};
  };

  WorkerPool(size_t workers, size_t queueCapacity) : capacity_(queueCapacity) {
    for (size_t i = 0; i < workers; ++i) threads_.emplace_back([this] { work(); });
  }
  ~WorkerPool() { shutdown(); }

  // False when every worker is busy and the queue is full.
  bool trySubmit(const std::shared_ptr<Job>& job) {
    std::lock_guard lock(mutex_);
    if (stopping_ || queue_.size() >= capacity_ + idle_) return false;
    queue_.push_back(job);
    ready_.notify_one();
    return true;
  }

  // Jobs waiting for a worker.
  size_t queued() const {
    std::lock_guard lock(mutex_);
    return queue_.size();
  }
  bool full() const {
    std::lock_guard lock(mutex_);
    return queue_.size() >= capacity_ + idle_;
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
  void work() {
    for (;;) {
      std::shared_ptr<Job> job;
      {
        std::unique_lock lock(mutex_);
        ++idle_;
        ready_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
        --idle_;
        if (queue_.empty()) return;
        job = std::move(queue_.front());
        queue_.pop_front();
      }
      if (!job->abandoned) job->run();
    }
  }

  size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::shared_ptr<Job>> queue_;
  std::vector<std::thread> threads_;
  size_t idle_ = 0;  // workers waiting for a job: a job for one of them does not queue
  bool stopping_ = false;
};

}  // namespace lucent
