#include "gpu/environment_maps.h"

#include "core/recently_used.h"
#include "environment/builtin_lighting.h"
#include "environment/environment_file.h"
#include "gpu/gpu_scene.h"

namespace lucent {
namespace {

std::unique_ptr<GpuEnvironment> upload(const VulkanContext& vulkan, const EnvironmentLighting& lighting) {
  std::vector<MipLevel> levels;
  std::vector<glm::vec4> texels;
  for (const EquirectImage& level : lighting.specular.levels) {
    levels.push_back({uint32_t(level.width), uint32_t(level.height), texels.size() * sizeof(glm::vec4)});
    for (const glm::vec3& t : level.texels) texels.emplace_back(t, 1.0f);
  }
  auto gpu = std::make_unique<GpuEnvironment>();
  gpu->specular = uploadImage(vulkan, vk::Format::eR32G32B32A32Sfloat, levels, texels.data(), texels.size() * sizeof(glm::vec4));
  gpu->irradiance = lighting.irradiance.coefficients;
  return gpu;
}

}  // namespace

const GpuEnvironment& EnvironmentMaps::environment(const ResolvedEnvironment& environment, const FileResolver& files,
                                                   const Cancellation& cancel, bool& reused) {
  const bool studio = environment.uri.empty();
  std::vector<uint8_t> bytes = studio ? std::vector<uint8_t>{} : files.read(environment.uri);
  const std::string source = studio ? "studio" : environment.uri;
  const Entry* hit = findAndRaise(entries_, [&](const Entry& e) { return e.source == source && e.bytes == bytes; });
  reused = hit != nullptr;
  if (reused) return *hit->gpu;
  // A data: URI is named by its key, not by its payload.
  const std::string name = environment.uri.rfind("data:", 0) == 0 ? "/environment/uri" : environment.uri;
  std::unique_ptr<GpuEnvironment> gpu =
      upload(vulkan_, studio ? studioLighting() : computeEnvironmentLighting(decodeEnvironmentFile(bytes, name, cancel)));
  entries_.push_front({source, std::move(bytes), std::move(gpu)});
  while (entries_.size() > kKept) entries_.pop_back();
  return *entries_.front().gpu;
}

const Image& EnvironmentMaps::brdfLut() {
  if (!*brdfLut_.image) {
    const BrdfLut& lut = lucent::brdfLut();
    const std::vector<MipLevel> level = {{uint32_t(lut.size), uint32_t(lut.size), 0}};
    brdfLut_ = uploadImage(vulkan_, vk::Format::eR32G32B32A32Sfloat, level, lut.texels.data(), lut.texels.size() * sizeof(glm::vec4));
  }
  return brdfLut_;
}

}  // namespace lucent
