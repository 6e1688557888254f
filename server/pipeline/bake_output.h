#pragma once
// What a bake is delivered as, by `lucent bake -o` and POST /v1/bake alike: the model carrying
// every material's bake (GLB: LUCENT_materials_translucency with the map or _THICKNESS), or one
// thickness map a material (a 16-bit or 8-bit PNG, or a 32-bit float EXR).
#include <optional>
#include <string>
#include <vector>

#include "core/file_resolver.h"
#include "pipeline/thickness_bakes.h"

namespace lucent {

enum class BakeOutput { Glb, Png, Exr };

// The output `name` names ("glb", "png", "exr", in any case: an extension without its dot, or a
// ?format value); nullopt for any other.
std::optional<BakeOutput> bakeOutputNamed(std::string name);
// Its media type: model/gltf-binary, image/png, image/x-exr.
std::string mediaType(BakeOutput output);

// A texture bake's map, encoded as `output` (Png at `pngBitDepth`, Exr at 32). A bake per
// vertex has no map: InputError at `where`, which says how to get its values instead
// (`askForGlb`: "write a .glb", "ask for ?format=glb").
std::vector<uint8_t> thicknessMapFile(const MaterialBake& bake, BakeOutput output, int pngBitDepth, const std::string& where,
                                      const std::string& askForGlb);

// The model, as read from `input` through `files` and loaded as `model`, with the bakes written
// into it (gltf_writer.h); `warnings` gets what has no place in the glTF.
std::vector<uint8_t> modelWithBakes(const std::vector<uint8_t>& input, const std::string& name, const FileResolver& files,
                                    const Model& model, const std::vector<MaterialBake>& bakes, Warnings& warnings);

}  // namespace lucent
