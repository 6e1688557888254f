#include "gpu_test.h"

#include "resolved_scene.h"

namespace lucent::test {

Renderer& sharedRenderer() {
  static Renderer renderer([] {
    RendererOptions o;
    o.vulkan.validation = true;
    if (const char* dir = std::getenv("LUCENT_CACHE_DIR")) o.shaderCacheDir = std::string(dir) + "/mesa";
    return o;
  }());
  return renderer;
}

RenderedImage GpuTest::render(const std::shared_ptr<const Model>& model, const std::string& sceneJson, ResolvedScene* resolvedOut,
                              const FileResolver* files) {
  const SceneDescription scene = parseScene(sceneJson);
  const ResolvedScene resolved = resolveScene(scene, *model);
  if (resolvedOut) *resolvedOut = resolved;
  const DirectoryResolver assets(assetsDir());
  return sharedRenderer().render(model, resolved, files ? *files : assets);
}

std::string assetsDir() { return LUCENT_ASSETS_DIR; }

}  // namespace lucent::test
