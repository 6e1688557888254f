// IdleConnections on its own, over socket pairs: a connection is handed back when its first
// byte comes, closed at its deadline or when the server stops, and the longest idle is closed
// past the capacity.
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "service/idle_connections.h"

namespace lucent {
namespace {

using namespace std::chrono_literals;
using Clock = IdleConnections::Clock;

struct Pair {
  int server = -1, client = -1;
  Pair() {
    int fds[2];
    socketpair(AF_UNIX, SOCK_STREAM, 0, fds);
    server = fds[0];
    client = fds[1];
  }
  ~Pair() { ::close(client); }
  // Whether the server's end was closed (the client reads end of file).
  bool closed() const {
    char c;
    return ::recv(client, &c, 1, MSG_DONTWAIT) == 0;
  }
};

class IdleConnectionsTest : public ::testing::Test {
 protected:
  std::mutex mutex;
  std::vector<std::pair<int, size_t>> handed;
  std::atomic<bool> running{true};
  size_t handedCount() {
    std::lock_guard lock(mutex);
    return handed.size();
  }
  std::unique_ptr<IdleConnections> make(size_t capacity) {
    return std::make_unique<IdleConnections>(
        capacity,
        [this](int fd, size_t left) {
          std::lock_guard lock(mutex);
          handed.emplace_back(fd, left);
        },
        [this] { return running.load(); });
  }
  template <typename Condition>
  static bool within(std::chrono::milliseconds limit, Condition&& condition) {
    for (const auto until = Clock::now() + limit; Clock::now() < until; std::this_thread::sleep_for(5ms))
      if (condition()) return true;
    return condition();
  }
};

TEST_F(IdleConnectionsTest, AConnectionIsHandedBackWhenItsRequestBegins) {
  auto idle = make(16);
  Pair p;
  idle->add(p.server, 7, Clock::now() + 10s);
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(handedCount(), 0u) << "nothing sent yet";
  ::send(p.client, "G", 1, 0);
  ASSERT_TRUE(within(500ms, [&] { return handedCount() == 1; }));
  EXPECT_EQ(handed[0], std::make_pair(p.server, size_t(7)));
  EXPECT_EQ(idle->held(), 0u);
  ::close(p.server);
}

TEST_F(IdleConnectionsTest, AConnectionIdlePastItsDeadlineIsClosed) {
  auto idle = make(16);
  Pair p;
  idle->add(p.server, 1, Clock::now() + 100ms);
  EXPECT_TRUE(within(1s, [&] { return p.closed(); }));
  EXPECT_EQ(handedCount(), 0u);
}

TEST_F(IdleConnectionsTest, PastItsCapacityTheLongestIdleIsClosed) {
  auto idle = make(2);
  Pair first, second, third;
  idle->add(first.server, 1, Clock::now() + 10s);
  idle->add(second.server, 1, Clock::now() + 10s);
  idle->add(third.server, 1, Clock::now() + 10s);
  EXPECT_TRUE(first.closed());
  EXPECT_FALSE(second.closed());
  EXPECT_EQ(idle->held(), 2u);
}

TEST_F(IdleConnectionsTest, AStoppingServerClosesEveryIdleConnectionAtOnce) {
  auto idle = make(16);
  Pair a, b;
  idle->add(a.server, 1, Clock::now() + 10s);
  idle->add(b.server, 1, Clock::now() + 10s);
  running = false;
  EXPECT_TRUE(within(500ms, [&] { return a.closed() && b.closed(); }));
}

}  // namespace
}  // namespace lucent
