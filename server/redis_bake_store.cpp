#include "redis_bake_store.h"

#include <cstdio>

#include <hiredis/hiredis.h>

#include "core/error.h"
#include "number_text.h"

namespace lucent {
namespace {

timeval timevalOf(std::chrono::milliseconds ms) {
  return {static_cast<time_t>(ms.count() / 1000), static_cast<suseconds_t>((ms.count() % 1000) * 1000)};
}

constexpr const char* kPrefix = "lucent:bake:";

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

template <typename Use>
bool RedisBakeStore::run(Use&& use, const char* command, const std::string& key, const std::string* value) {
  redisContext* c = connection();
  if (!c) return false;
  const std::string k = kPrefix + key;
  auto* reply = static_cast<redisReply*>(value ? redisCommand(c, command, k.data(), k.size(), value->data(), value->size())
                                               : redisCommand(c, command, k.data(), k.size()));
  if (!reply) {
    failed("did not answer");
    return false;
  }
  const bool ok = reply->type != REDIS_REPLY_ERROR && use(*reply);
  freeReplyObject(reply);
  if (!ok) failed("answered with an error");
  return ok;
}

std::optional<bake::BakeResult> RedisBakeStore::load(const std::string& key) {
  std::lock_guard lock(mutex_);
  std::optional<bake::BakeResult> result;
  run(
      [&](const redisReply& r) {
        if (r.type == REDIS_REPLY_STRING) result = bake::decodeBakeEntry(std::string(r.str, r.len));  // torn or corrupt: a miss
        return r.type == REDIS_REPLY_STRING || r.type == REDIS_REPLY_NIL;
      },
      "GET %b", key);
  return result;
}

void RedisBakeStore::store(const std::string& key, const bake::BakeResult& result) {
  const std::string bytes = bake::encodeBakeEntry(result);
  std::lock_guard lock(mutex_);
  run([](const redisReply& r) { return r.type == REDIS_REPLY_STATUS; }, "SET %b %b", key, &bytes);
}

uint64_t RedisBakeStore::errors() const {
  std::lock_guard lock(mutex_);
  return errors_;
}

}  // namespace lucent
