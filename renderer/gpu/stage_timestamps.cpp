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
  auto [result, ticks] = pool_.getResults<uint64_t>(0, kCount, kCount * sizeof(uint64_t), sizeof(uint64_t),
                                                    vk::QueryResultFlagBits::e64 | vk::QueryResultFlagBits::eWait);
  if (result != vk::Result::eSuccess) {
    stats.gbufferMs = frameMs;
    return;
  }
  auto ms = [&](Stamp from, Stamp to) { return (ticks[to] - ticks[from]) * msPerTick_; };
  stats.gbufferMs = ms(kStart, kGbuffer);
  stats.lightingMs = ms(kGbuffer, kLighting);
  stats.postMs = ms(kLighting, kPost);
  stats.readbackMs = ms(kPost, kReadback);
}

}  // namespace lucent
