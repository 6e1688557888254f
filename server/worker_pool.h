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
    // Does the work and returns how to hand its result over. The pool marks the worker free
    // before it hands over, so a client that sends its next request the moment it has an
    // answer finds the worker free, never a 503.
    std::function<std::function<void()>()> run;
    std::atomic<bool> abandoned{false};
  };

  WorkerPool(size_t workers, size_t queueCapacity) : capacity_(queueCapacity) {
    for (size_t i = 0; i < workers; ++i) threads_.emplace_back([this] { work(); });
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

  // Jobs waiting for a worker.
  size_t queued() const {
    std::lock_guard lock(mutex_);
    return queue_.size();
  }
  bool full() const {
    std::lock_guard lock(mutex_);
    return queue_.size() >= capacity_ + free();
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
  size_t free() const { return threads_.size() - busy_; }  // with the mutex held

  void work() {
    for (;;) {
      std::shared_ptr<Job> job;
      {
        std::unique_lock lock(mutex_);
        ready_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
        if (queue_.empty()) return;
        job = std::move(queue_.front());
        queue_.pop_front();
        ++busy_;
      }
      std::function<void()> handOver = job->abandoned ? std::function<void()>() : job->run();
      {
        std::lock_guard lock(mutex_);
        --busy_;
      }
      if (handOver) handOver();
    }
  }

  size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::shared_ptr<Job>> queue_;
  std::vector<std::thread> threads_;
  size_t busy_ = 0;  // workers running a job; a job for a free one does not count as queued
  bool stopping_ = false;
};

}  // namespace lucent
