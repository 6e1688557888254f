#include "pipeline/redis_bake_store.h"

#include <sys/socket.h>

#include <cstdio>

#include <hiredis/hiredis.h>

#include "core/error.h"
#include "core/number_text.h"
#include "pipeline/socket_wait.h"

namespace lucent {
namespace {

timeval timevalOf(std::chrono::milliseconds ms) {
  return {static_cast<time_t>(ms.count() / 1000), static_cast<suseconds_t>((ms.count() % 1000) * 1000)};
}

constexpr const char* kPrefix = "lucent:bake:";
// What a reply carries besides an entry: "$<length>\r\n" before it and "\r\n" after, or a
// status or error line.
constexpr size_t kReplyFraming = 1024;

}  // namespace

RedisBakeStore::RedisBakeStore(const std::string& address, const std::string& where, std::chrono::milliseconds timeout)
    : timeout_(timeout) {
  const size_t colon = address.rfind(':');
  if (colon == std::string::npos || colon == 0) throw InputError(where, "expects HOST:PORT, got '" + address + "'");
  host_ = address.substr(0, colon);
  port_ = static_cast<int>(parseInteger(where, address.substr(colon + 1), 1, 65535));
}

RedisBakeStore::~RedisBakeStore() {
  if (context_) redisFree(context_);
}

void RedisBakeStore::failed(const char* what) {
  ++errors_;
  if (!said_) {
    std::fprintf(stderr, "lucent: warning: the shared bake cache at %s:%d %s (%s); renders bake without it, and it is retried\n",
                 host_.c_str(), port_, what, context_ && context_->errstr[0] ? context_->errstr : "no answer");
    said_ = true;
  }
  if (context_) redisFree(context_);
  context_ = nullptr;
  retryAfter_ = std::chrono::steady_clock::now() + std::chrono::seconds(1);
}

redisContext* RedisBakeStore::connection() {
  if (context_) return context_;
  if (std::chrono::steady_clock::now() < retryAfter_) return nullptr;
  context_ = redisConnectWithTimeout(host_.c_str(), port_, timevalOf(timeout_));
  if (!context_ || context_->err || redisSetTimeout(context_, timevalOf(timeout_)) != REDIS_OK) {
    failed("cannot be reached");
    return nullptr;
  }
  said_ = false;  // reachable again: the next failure is news
  return context_;
}

// Sends the command the context holds and reads its reply, within one deadline for the whole
// exchange and `maxReplyBytes` for what the server sends. hiredis's own timeout is per read, so
// a server trickling a byte at a time held a worker for good, and it buffers a reply whole
// before handing it over, so "$9000000000" grew to 4.3 GB: here the socket is read by us and
// fed to hiredis's parser, counted. Null, with `what` said, on a failure.
redisReply* RedisBakeStore::exchange(redisContext* c, std::chrono::steady_clock::time_point deadline, size_t maxReplyBytes,
                                     const char*& what) {
  what = "did not answer in time";
  for (int sent = 0; !sent;)
    if (!waitFor(c->fd, POLLOUT, deadline) || redisBufferWrite(c, &sent) != REDIS_OK) return nullptr;
  size_t received = 0;
  for (;;) {
    void* reply = nullptr;
    if (redisGetReplyFromReader(c, &reply) != REDIS_OK) {
      what = "sent a reply that is not RESP";
      return nullptr;
    }
    if (reply) return static_cast<redisReply*>(reply);
    if (!waitFor(c->fd, POLLIN, deadline)) return nullptr;
    char buffer[16384];
    const ssize_t n = ::recv(c->fd, buffer, sizeof buffer, 0);
    if (n <= 0) {
      what = "closed the connection";
      return nullptr;
    }
    if ((received += size_t(n)) > maxReplyBytes) {
      what = "sent a reply larger than the entry asked for could be";
      return nullptr;
    }
    redisReaderFeed(c->reader, buffer, size_t(n));
  }
}

template <typename Use>
bool RedisBakeStore::run(Use&& use, size_t maxReplyBytes, const char* command, const std::string& key, const std::string* value) {
  redisContext* c = connection();
  if (!c) return false;
  const std::string k = kPrefix + key;
  const int appended = value ? redisAppendCommand(c, command, k.data(), k.size(), value->data(), value->size())
                             : redisAppendCommand(c, command, k.data(), k.size());
  // The deadline: the timeout, and a second for each 64 MiB the command moves.
  const size_t moved = maxReplyBytes + (value ? value->size() : 0);
  const auto deadline = std::chrono::steady_clock::now() + timeout_ + std::chrono::milliseconds(moved / (64 << 20) * 1000);
  const char* what = "could not be sent the command";
  redisReply* reply = appended == REDIS_OK ? exchange(c, deadline, maxReplyBytes, what) : nullptr;
  if (!reply) {
    failed(what);
    return false;
  }
  const bool ok = reply->type != REDIS_REPLY_ERROR && use(*reply);
  freeReplyObject(reply);
  if (!ok) failed("answered with an error");
  return ok;
}

std::optional<bake::BakeResult> RedisBakeStore::load(const std::string& key, size_t maxEntryBytes) {
  std::lock_guard lock(mutex_);
  std::optional<bake::BakeResult> result;
  run(
      [&](const redisReply& r) {
        if (r.type == REDIS_REPLY_STRING) result = bake::decodeBakeEntry(std::string(r.str, r.len));  // torn or corrupt: a miss
        return r.type == REDIS_REPLY_STRING || r.type == REDIS_REPLY_NIL;
      },
      maxEntryBytes + kReplyFraming, "GET %b", key);
  return result;
}

void RedisBakeStore::store(const std::string& key, const bake::BakeResult& result) {
  const std::string bytes = bake::encodeBakeEntry(result);
  std::lock_guard lock(mutex_);
  run([](const redisReply& r) { return r.type == REDIS_REPLY_STATUS; }, kReplyFraming, "SET %b %b", key, &bytes);
}

uint64_t RedisBakeStore::errors() const {
  std::lock_guard lock(mutex_);
  return errors_;
}

}  // namespace lucent
