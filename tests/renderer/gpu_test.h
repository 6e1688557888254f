#pragma once
// One Renderer for the whole test binary, with the Vulkan validation layer on; every test
// that renders fails if the layer said anything during it.
#include <gtest/gtest.h>

#include "core/file_resolver.h"
#include "gpu/renderer.h"
#include "model/model.h"
#include "scene/scene_description.h"
#include "scratch_directory.h"

namespace lucent::test {

Renderer& sharedRenderer();

class GpuTest : public ::testing::Test {
 protected:
  void SetUp() override { before_ = sharedRenderer().validationMessageCount(); }
  void TearDown() override {
    const Renderer& renderer = sharedRenderer();
    EXPECT_EQ(renderer.validationMessageCount(), before_) << "Vulkan validation messages:\n"
                                                          << [&] {
                                                               std::string all;
                                                               for (const auto& m : renderer.validationMessages()) all += m + "\n";
                                                               return all;
                                                             }();
  }

  // Renders `model` under the scene JSON (its model.uri is ignored); the textures it names
  // come from `files`, by default tests/assets.
  RenderedFrame render(const std::shared_ptr<const Model>& model, const std::string& sceneJson, ResolvedScene* resolvedOut = nullptr,
                       const FileResolver* files = nullptr);

 private:
  uint32_t before_ = 0;
};

std::string assetsDir();  // tests/assets in the source tree

// The AOV layer `aov` of a frame rendered with it (RGBA floats); throws if it was not asked for.
const std::vector<float>& layer(const RenderedImage& img, Aov aov);

// The RGB of pixel `p` of an RGBA float layer.
inline glm::dvec3 at(const std::vector<float>& data, size_t p) { return {data[p * 4], data[p * 4 + 1], data[p * 4 + 2]}; }

// The model at `path`, its files read from its directory.
std::shared_ptr<const Model> loadModelFile(const std::string& path, Warnings& warnings);

}  // namespace lucent::test
