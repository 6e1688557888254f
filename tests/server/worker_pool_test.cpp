// WorkerPool on its own: admission (workers + queue, then refusal), cancelled jobs dropped
// unrun, the worker free before the hand-over, and stuck workers.
#include <future>

#include <gtest/gtest.h>

#include "service/worker_pool.h"

namespace lucent {
namespace {

using namespace std::chrono_literals;
using Clock = WorkerPool::Clock;

// A job that runs until `release` is set, and says when it has started.
struct BlockingJob {
  std::shared_ptr<WorkerPool::Job> job = std::make_shared<WorkerPool::Job>(Clock::now() + 1h);
  std::promise<void> started, release;
  std::shared_future<void> released = release.get_future().share();
  std::atomic<bool> ran{false};
  BlockingJob() {
    job->run = [this]() -> std::function<void()> {
      ran = true;
      started.set_value();
      released.wait();
      return {};
    };
  }
};

TEST(WorkerPool, AdmitsAWorkerAndAQueueSlotEachThenRefuses) {
  WorkerPool pool(1, 1);
  BlockingJob running, queued, refused;
  ASSERT_TRUE(pool.trySubmit(running.job));
  running.started.get_future().wait();
  EXPECT_TRUE(pool.trySubmit(queued.job));
  EXPECT_EQ(pool.queued(), 1u);
  EXPECT_TRUE(pool.full());
  EXPECT_FALSE(pool.trySubmit(refused.job));
  running.release.set_value();
  queued.release.set_value();
  pool.shutdown();
  EXPECT_TRUE(queued.ran);
  EXPECT_FALSE(refused.ran);
}

TEST(WorkerPool, ACancelledJobIsDroppedUnrun) {
  WorkerPool pool(1, 1);
  BlockingJob running, cancelled;
  ASSERT_TRUE(pool.trySubmit(running.job));
  running.started.get_future().wait();
  ASSERT_TRUE(pool.trySubmit(cancelled.job));
  cancelled.job->cancel.cancel();
  running.release.set_value();
  cancelled.release.set_value();
  pool.shutdown();
  EXPECT_FALSE(cancelled.ran);
}

// issue 24: a request answered 504 kept its queue slot until a worker reached it, and the
// service answered 503 meanwhile.
TEST(WorkerPool, AWithdrawnJobFreesItsQueueSlotAtOnce) {
  WorkerPool pool(1, 1);
  BlockingJob running, withdrawn, next;
  ASSERT_TRUE(pool.trySubmit(running.job));
  running.started.get_future().wait();
  ASSERT_TRUE(pool.trySubmit(withdrawn.job));
  EXPECT_TRUE(pool.full());
  pool.withdraw(withdrawn.job);
  EXPECT_EQ(pool.queued(), 0u);
  EXPECT_TRUE(pool.trySubmit(next.job)) << "the slot is free while the worker is still busy";
  running.release.set_value();
  withdrawn.release.set_value();
  next.release.set_value();
  pool.shutdown();
  EXPECT_FALSE(withdrawn.ran);
  EXPECT_TRUE(next.ran);
}

TEST(WorkerPool, TheWorkerIsFreeBeforeTheResultIsHandedOver) {
  WorkerPool pool(1, 0);
  std::promise<bool> fullDuringHandOver;
  auto job = std::make_shared<WorkerPool::Job>(Clock::now() + 1h);
  job->run = [&]() -> std::function<void()> { return [&] { fullDuringHandOver.set_value(pool.full()); }; };
  ASSERT_TRUE(pool.trySubmit(job));
  EXPECT_FALSE(fullDuringHandOver.get_future().get());
}

TEST(WorkerPool, AllStuckOnlyWhenEveryWorkerIsPastTheLimit) {
  WorkerPool pool(1, 0);
  EXPECT_FALSE(pool.allStuck(0ms)) << "an idle worker is not stuck";
  BlockingJob running;
  ASSERT_TRUE(pool.trySubmit(running.job));
  running.started.get_future().wait();
  EXPECT_FALSE(pool.allStuck(1h));
  std::this_thread::sleep_for(20ms);
  EXPECT_TRUE(pool.allStuck(10ms));
  running.release.set_value();
  pool.shutdown();  // before `running`, which the worker still reads, is destroyed
}

}  // namespace
}  // namespace lucent
