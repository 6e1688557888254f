#include "service/metrics.h"

#include <sstream>

namespace lucent {

void Metrics::countRequest(const std::string& route, int status) {
  std::lock_guard lock(mutex_);
  ++requests_[{route, status}];
}

void Metrics::observeStage(const std::string& stage, double seconds) {
  std::lock_guard lock(mutex_);
  Histogram& h = stages_[stage];
  for (size_t i = 0; i < kBuckets.size(); ++i)
    if (seconds <= kBuckets[i]) {
      ++h.counts[i];
      break;
    }
  ++h.count;
  h.sum += seconds;
}

void Metrics::countCache(const std::string& cache, bool hit) {
  std::lock_guard lock(mutex_);
  ++cache_[{cache, hit}];
}

void Metrics::setCacheBytes(const std::string& cache, uint64_t bytes) {
  std::lock_guard lock(mutex_);
  cacheBytes_[cache] = bytes;
}

std::string Metrics::prometheus(size_t queueDepth) const {
  std::lock_guard lock(mutex_);
  std::ostringstream o;
  o << "# HELP lucent_requests_total HTTP requests by route and status.\n# TYPE lucent_requests_total counter\n";
  for (const auto& [key, n] : requests_)
    o << "lucent_requests_total{route=\"" << key.first << "\",status=\"" << key.second << "\"} " << n << "\n";
  o << "# HELP lucent_stage_seconds Time spent per stage of a request.\n# TYPE lucent_stage_seconds histogram\n";
  for (const auto& [stage, h] : stages_) {
    uint64_t cumulative = 0;
    for (size_t i = 0; i < kBuckets.size(); ++i) {
      cumulative += h.counts[i];
      o << "lucent_stage_seconds_bucket{stage=\"" << stage << "\",le=\"" << kBuckets[i] << "\"} " << cumulative << "\n";
    }
    o << "lucent_stage_seconds_bucket{stage=\"" << stage << "\",le=\"+Inf\"} " << h.count << "\n";
    o << "lucent_stage_seconds_sum{stage=\"" << stage << "\"} " << h.sum << "\n";
    o << "lucent_stage_seconds_count{stage=\"" << stage << "\"} " << h.count << "\n";
  }
  o << "# HELP lucent_queue_depth Requests waiting for a render worker.\n# TYPE lucent_queue_depth gauge\n"
    << "lucent_queue_depth " << queueDepth << "\n";
  o << "# HELP lucent_renders_in_flight Requests a worker is rendering or baking.\n# TYPE lucent_renders_in_flight gauge\n"
    << "lucent_renders_in_flight " << inFlight.load() << "\n";
  o << "# HELP lucent_cache_requests_total Cache lookups by cache and result.\n# TYPE lucent_cache_requests_total counter\n";
  for (const auto& [key, n] : cache_)
    o << "lucent_cache_requests_total{cache=\"" << key.first << "\",result=\"" << (key.second ? "hit" : "miss") << "\"} " << n << "\n";
  o << "# HELP lucent_cache_bytes Bytes held by each cache.\n# TYPE lucent_cache_bytes gauge\n";
  for (const auto& [cache, bytes] : cacheBytes_) o << "lucent_cache_bytes{cache=\"" << cache << "\"} " << bytes << "\n";
  return o.str();
}

}  // namespace lucent
