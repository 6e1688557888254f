#pragma once
// RedisBakeStore: the bake cache that replicas and tasks on many hosts share, in Redis
// (`lucent serve --bake-redis HOST:PORT`). Entries are keyed as the disk cache keys them (the
// content hash of the geometry and the settings) and hold the disk cache's bytes, checked by
// their hash when read. Best effort: a Redis that is down, slow or answers oddly is a miss (or
// a store not made), never a failed request; after a failure it is left alone for a second
// before the next try, so that a dead server costs each request one timeout at most.
#include <chrono>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "bake_cache.h"

struct redisContext;
struct redisReply;

namespace lucent {

class RedisBakeStore {
 public:
  // `address`: HOST:PORT; InputError at `where` when it is not one.
  RedisBakeStore(const std::string& address, const std::string& where, std::chrono::milliseconds timeout = std::chrono::milliseconds(300));
  ~RedisBakeStore();

  // `maxEntryBytes`: the most an entry for this key can be (bake::maxEntryBytes); a server that
  // sends more is a failure, and so is one that does not answer within the timeout (and a
  // second a 64 MiB it moves), however slowly it trickles.
  std::optional<bake::BakeResult> load(const std::string& key, size_t maxEntryBytes);
  void store(const std::string& key, const bake::BakeResult& result);

  uint64_t errors() const;  // commands that failed: the server unreachable, slow, or odd

 private:
  // The connection, made (again) when there is none and no failure in the last second.
  redisContext* connection();
  void failed(const char* what);
  // Runs `command` (a format with %b arguments) and hands its reply, of at most `maxReplyBytes`,
  // to `use`; false on failure.
  template <typename Use>
  bool run(Use&& use, size_t maxReplyBytes, const char* command, const std::string& key, const std::string* value = nullptr);
  redisReply* exchange(redisContext* c, std::chrono::steady_clock::time_point deadline, size_t maxReplyBytes, const char*& what);

  std::string host_;
  int port_ = 0;
  std::chrono::milliseconds timeout_;
  mutable std::mutex mutex_;
  redisContext* context_ = nullptr;
  std::chrono::steady_clock::time_point retryAfter_{};
  uint64_t errors_ = 0;
  bool said_ = false;  // the first failure is logged, the rest counted
};

}  // namespace lucent
