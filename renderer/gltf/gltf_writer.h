#pragma once
// Writes a model back as GLB with baked thickness attached (baking.md, "Output"): each
// material gets LUCENT_materials_translucency, with a thicknessTexture (texture mode) or
// a _THICKNESS attribute on its primitives (vertex mode); everything else of the input is
// kept. External buffers and images of a .gltf are embedded, so the GLB stands alone.
#include <cstdint>
#include <string>
#include <vector>

#include "core/file_resolver.h"
#include "gltf/gltf_loader.h"
#include "model/model.h"

namespace lucent {

struct ThicknessAttachment {
  int material = 0;    // index into Model::materials (== the glTF material)
  int resolution = 0;  // texture mode: a square map, row 0 at v = 0
  int channels = 1;    // 1 grey, 3 R G B; the values channel after channel
  std::vector<float> map;
  std::vector<float> vertexValues;  // vertex mode: per Model vertex
};

// `input` and `files` as given to loadModel, which produced `model`. Values that have no
// place in the glTF (a primitive without a material; a mesh several nodes instance keeps
// the values of its first instance) are reported in `warnings`.
std::vector<uint8_t> glbWithThickness(const std::vector<uint8_t>& input, const std::string& name, const FileResolver& files,
                                      const Model& model, const std::vector<ThicknessAttachment>& attachments, Warnings& warnings);

}  // namespace lucent
