#pragma once
// Metrics in the Prometheus text format (version 0.0.4): requests by route and status,
// latency histograms by stage, queue depth, renders in flight, cache hits, misses and bytes.
#include <array>
#include <atomic>
#include <map>
#include <mutex>
#include <string>
#include <utility>

namespace lucent {

class Metrics {
 public:
  void countRequest(const std::string& route, int status);
  void observeStage(const std::string& stage, double seconds);
  void countCache(const std::string& cache, bool hit);
  void setCacheBytes(const std::string& cache, uint64_t bytes);
  std::atomic<int> inFlight{0};

  // `queueDepth`: requests waiting for a worker now (the pool knows; nothing here copies it).
  std::string prometheus(size_t queueDepth) const;

 private:
  static constexpr std::array<double, 12> kBuckets = {0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1, 2.5, 10};
  struct Histogram {
    std::array<uint64_t, kBuckets.size()> counts{};  // cumulative on output, not here
    uint64_t count = 0;
    double sum = 0;
  };
  mutable std::mutex mutex_;
  std::map<std::pair<std::string, int>, uint64_t> requests_;
  std::map<std::string, Histogram> stages_;
  std::map<std::pair<std::string, bool>, uint64_t> cache_;
  std::map<std::string, uint64_t> cacheBytes_;
};

}  // namespace lucent
