// RedisBakeStore against a real redis-server on loopback: entries round-trip, a corrupt or
// torn value is a miss, and a server that goes away mid-run costs a miss, not a failure, and
// is used again once it is back.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "core/error.h"
#include "pipeline/redis_bake_store.h"
#include "redis_server.h"

namespace lucent {
namespace {

// The most an entry of sample() can be, as ThicknessBakes computes it for its mesh.
const size_t kEntryBytes = bake::maxEntryBytes(bake::Settings{bake::Mode::Vertex}, 1000);

bake::BakeResult sample() {
  bake::BakeResult r;
  r.mode = bake::Mode::Vertex;
  r.reason = "no UVs";
  for (int i = 0; i < 1000; ++i) r.vertexValues.push_back(float(i) / 1000);
  return r;
}

TEST(RedisBakeStore, AnEntryRoundTrips) {
  test::RedisServer redis;
  ASSERT_TRUE(redis.running());
  RedisBakeStore store(redis.address(), "--bake-redis");
  EXPECT_FALSE(store.load("k", kEntryBytes));
  store.store("k", sample());
  const auto back = store.load("k", kEntryBytes);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->vertexValues, sample().vertexValues);
  EXPECT_EQ(back->reason, "no UVs");
  EXPECT_EQ(store.errors(), 0u);
}

TEST(RedisBakeStore, ACorruptValueIsAMiss) {
  test::RedisServer redis;
  RedisBakeStore store(redis.address(), "--bake-redis");
  store.store("k", sample());
  redis.cli("SETRANGE lucent:bake:k 100 XXXX");  // a flipped run of bytes: the hash no longer holds
  EXPECT_FALSE(store.load("k", kEntryBytes));
  redis.cli("SET lucent:bake:k short");
  EXPECT_FALSE(store.load("k", kEntryBytes));
  EXPECT_EQ(store.errors(), 0u) << "a bad value is a miss, not a failure of the server";
}

TEST(RedisBakeStore, AServerThatGoesAwayIsAMissAndIsUsedAgainWhenBack) {
  test::RedisServer redis;
  RedisBakeStore store(redis.address(), "--bake-redis");
  store.store("k", sample());
  redis.stop();
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(store.load("k", kEntryBytes));
  store.store("j", sample());                  // no throw
  EXPECT_FALSE(store.load("k", kEntryBytes));  // within the second after a failure: not even tried
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
  EXPECT_GE(store.errors(), 1u);
  redis.start();
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  store.store("k", sample());
  EXPECT_TRUE(store.load("k", kEntryBytes));
}

// A server on loopback that answers every connection with `reply`, then `trickle` (one byte of
// it every 50 ms, forever) or a flood of `flood` as fast as the client reads, until it hangs up.
class HostileRedis {
 public:
  HostileRedis(std::string reply, std::string trickle, bool flood) {
    listener_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::bind(listener_, reinterpret_cast<sockaddr*>(&a), sizeof a);
    ::listen(listener_, 4);
    socklen_t length = sizeof a;
    ::getsockname(listener_, reinterpret_cast<sockaddr*>(&a), &length);
    port_ = ntohs(a.sin_port);
    thread_ = std::thread([=, this] {
      const int c = ::accept(listener_, nullptr, nullptr);
      if (c < 0) return;
      char command[4096];
      ::recv(c, command, sizeof command, 0);
      ::send(c, reply.data(), reply.size(), MSG_NOSIGNAL);
      const std::string chunk(1 << 16, 'x');
      while (!stop_) {
        const ssize_t n = flood ? ::send(c, chunk.data(), chunk.size(), MSG_NOSIGNAL) : ::send(c, trickle.data(), 1, MSG_NOSIGNAL);
        if (n <= 0) break;
        if (!flood) std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
      ::close(c);
    });
  }
  ~HostileRedis() {
    stop_ = true;
    ::shutdown(listener_, SHUT_RDWR);
    ::close(listener_);
    thread_.join();
  }
  std::string address() const { return "127.0.0.1:" + std::to_string(port_); }

 private:
  int listener_ = -1, port_ = 0;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

double peakRssMiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

// The second probe (issue 24): "$9000000000" grew hiredis's buffer to 4.3 GB, and a server that
// trickled its reply held the caller for good (hiredis's timeout is per read).
TEST(RedisBakeStore, AHugeReplyIsRefusedAtTheEntrysBound) {
  HostileRedis redis("$9000000000\r\n", "", true);
  RedisBakeStore store(redis.address(), "--bake-redis");
  const double before = peakRssMiB();
  EXPECT_FALSE(store.load("k", kEntryBytes));
  EXPECT_LT(peakRssMiB() - before, 32.0);
  EXPECT_EQ(store.errors(), 1u);
}

TEST(RedisBakeStore, ATrickledReplyEndsAtTheDeadline) {
  HostileRedis redis("$100\r\n", "y", false);
  RedisBakeStore store(redis.address(), "--bake-redis", std::chrono::milliseconds(300));
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(store.load("k", kEntryBytes));
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(1300)) << "300 ms and a second per 64 MiB, at most";
  EXPECT_EQ(store.errors(), 1u);
}

TEST(RedisBakeStore, AReplyThatIsNotRespIsAFailure) {
  HostileRedis redis("HTTP/1.1 200 OK\r\n", "", false);
  RedisBakeStore store(redis.address(), "--bake-redis");
  EXPECT_FALSE(store.load("k", kEntryBytes));
  EXPECT_EQ(store.errors(), 1u);
}

TEST(RedisBakeStore, AnAddressThatIsNotHostAndPortIsRefused) {
  EXPECT_THROW(RedisBakeStore("localhost", "--bake-redis"), InputError);
  EXPECT_THROW(RedisBakeStore("localhost:0", "--bake-redis"), InputError);
  EXPECT_THROW(RedisBakeStore(":6379", "--bake-redis"), InputError);
}

}  // namespace
}  // namespace lucent
