#include "gpu_test.h"

#include <filesystem>
#include <stdexcept>

#include "core/file_resolver.h"
#include "gltf/gltf_loader.h"
#include "gpu/process_settings.h"
#include "scene/resolved_scene.h"

namespace lucent::test {

Renderer& sharedRenderer() {
  static Renderer renderer([] {
    RendererOptions o;
    o.vulkan.validation = true;
    if (const char* dir = std::getenv("LUCENT_CACHE_DIR")) useMesaShaderCache(std::string(dir) + "/mesa");
    return o;
  }());
  return renderer;
}

RenderedFrame GpuTest::render(const std::shared_ptr<const Model>& model, const std::string& sceneJson, ResolvedScene* resolvedOut,
                              const FileResolver* files) {
  const SceneDescription scene = parseScene(sceneJson);
  const ResolvedScene resolved = resolveScene(scene, *model);
  if (resolvedOut) *resolvedOut = resolved;
  const DirectoryResolver assets(assetsDir());
  return sharedRenderer().render(model, resolved, files ? *files : assets);
}

std::string assetsDir() { return LUCENT_ASSETS_DIR; }

const std::vector<float>& layer(const RenderedImage& img, Aov aov) {
  for (const auto& [a, data] : img.aovs)
    if (a == aov) return data;
  throw std::logic_error("AOV missing");
}

std::shared_ptr<const Model> loadModelFile(const std::string& path, Warnings& warnings) {
  const DirectoryResolver files(std::filesystem::path(path).parent_path().string());
  return loadModel(readFile(path), path, files, warnings);
}

}  // namespace lucent::test
