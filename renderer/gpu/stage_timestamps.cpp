#include "gpu/stage_timestamps.h"

namespace lucent {

StageTimestamps::StageTimestamps(const VulkanContext& vulkan)
    : pool_(vulkan.device(), vk::QueryPoolCreateInfo({}, vk::QueryType::eTimestamp, kCount)),
      msPerTick_(vulkan.timestampPeriodNs() * 1e-6) {}

void StageTimestamps::reset(const vk::raii::CommandBuffer& cmd) const { cmd.resetQueryPool(*pool_, 0, kCount); }

void StageTimestamps::write(const vk::raii::CommandBuffer& cmd, vk::PipelineStageFlagBits stage, Stamp stamp) const {
  cmd.writeTimestamp(stage, *pool_, stamp);
}

void StageTimestamps::read(RenderStats& stats, double frameMs) const {
  // Not a structured binding: clang 14 (scripts/fuzz.sh) cannot capture one in the lambda below.
  const auto results = pool_.getResults<uint64_t>(0, kCount, kCount * sizeof(uint64_t), sizeof(uint64_t),
                                                  vk::QueryResultFlagBits::e64 | vk::QueryResultFlagBits::eWait);
  const std::vector<uint64_t>& ticks = results.second;
  if (results.first != vk::Result::eSuccess) {
    stats.gbufferMs = frameMs;
    return;
  }
  auto ms = [&](Stamp from, Stamp to) { return (ticks[to] - ticks[from]) * msPerTick_; };
  stats.shadowMs = ms(kStart, kShadows);
  stats.gbufferMs = ms(kShadows, kGbuffer);
  stats.lightingMs = ms(kGbuffer, kLighting);
  stats.postMs = ms(kLighting, kPost);
  stats.readbackMs = ms(kPost, kReadback);
}

}  // namespace lucent
