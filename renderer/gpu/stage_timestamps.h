#pragma once
// StageTimestamps: device timestamps written between the stages of a frame, read back as
// the stage times of RenderStats.
#include <vulkan/vulkan_raii.hpp>

#include "gpu/render_stats.h"
#include "gpu/vulkan_context.h"

namespace lucent {

class StageTimestamps {
 public:
  enum Stamp { kStart, kShadows, kGbuffer, kLighting, kPost, kReadback, kCount };

  explicit StageTimestamps(const VulkanContext& vulkan);

  void reset(const vk::raii::CommandBuffer& cmd) const;
  // When the work recorded before `stage` has finished.
  void write(const vk::raii::CommandBuffer& cmd, vk::PipelineStageFlagBits stage, Stamp stamp) const;
  // The stage times into `stats`; without timestamps, all of `frameMs` counts as the G-buffer's.
  void read(RenderStats& stats, double frameMs) const;

 private:
  vk::raii::QueryPool pool_;
  double msPerTick_;
};

}  // namespace lucent
