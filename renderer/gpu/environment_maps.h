#pragma once
// EnvironmentMaps: the environments a Renderer lights with, on the device. Each is computed
// once (environment/environment_lighting.h: SH and prefiltered levels) and kept while it is
// among the last few used, keyed by its source: the built-in studio, or a file's bytes
// (compared whole, so two requests that name the same file with different bytes never share
// one). The split-sum BRDF table, the same for every environment, is uploaded on first use:
// a scene without an environment computes and binds nothing of this.
#include <array>
#include <list>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/cancellation.h"
#include "core/file_resolver.h"
#include "gpu/vulkan_context.h"
#include "scene/resolved_scene.h"

namespace lucent {

struct GpuEnvironment {
  Image specular;                        // RGBA32F, one mip level per roughness (specular_prefilter.h)
  std::array<glm::dvec3, 9> irradiance;  // E(n) / pi (irradiance_sh.h)
};

class EnvironmentMaps {
 public:
  explicit EnvironmentMaps(const VulkanContext& vulkan) : vulkan_(vulkan) {}

  // The studio, or the scene's file read through `files`. Throws InputError for a file that is
  // not an environment (environment_file.h). `reused`: it was on the device already.
  const GpuEnvironment& environment(const ResolvedEnvironment& environment, const FileResolver& files, const Cancellation& cancel,
                                    bool& reused);
  const Image& brdfLut();

 private:
  struct Entry {
    std::string source;  // "studio", or the file's URI
    std::vector<uint8_t> bytes;
    std::unique_ptr<GpuEnvironment> gpu;
  };
  static constexpr size_t kKept = 4;

  const VulkanContext& vulkan_;
  std::list<Entry> entries_;  // most recent first
  Image brdfLut_;
};

}  // namespace lucent
