#include "pipeline/bake_output.h"

#include <algorithm>
#include <cctype>

#include "core/invariant.h"
#include "gltf/gltf_writer.h"
#include "image/image_output.h"

namespace lucent {
namespace {

// The bakes as the glTF writer takes them.
std::vector<ThicknessAttachment> attachmentsOf(const std::vector<MaterialBake>& bakes) {
  std::vector<ThicknessAttachment> out;
  for (const MaterialBake& b : bakes)
    out.push_back({b.material, b.result.resolution, b.result.channels, b.result.map, b.result.vertexValues});
  return out;
}

}  // namespace

std::optional<BakeOutput> bakeOutputNamed(std::string name) {
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (name == "glb") return BakeOutput::Glb;
  if (name == "png") return BakeOutput::Png;
  if (name == "exr") return BakeOutput::Exr;
  return std::nullopt;
}

std::string mediaType(BakeOutput output) {
  return output == BakeOutput::Glb ? "model/gltf-binary" : mimeType(output == BakeOutput::Exr ? ImageFormat::Exr : ImageFormat::Png);
}

std::vector<uint8_t> thicknessMapFile(const MaterialBake& bake, BakeOutput output, int pngBitDepth, const std::string& where,
                                      const std::string& askForGlb) {
  LUCENT_CHECK(output != BakeOutput::Glb, "a map is a PNG or an EXR; a GLB is modelWithBakes'");
  const bake::BakeResult& r = bake.result;
  if (r.mode != bake::Mode::Texture)
    throw InputError(where, "material '" + bake.name + "' was baked per vertex (" + r.reason + "): " + askForGlb + " to keep its values",
                     InputErrorKind::Unrenderable);
  const bool exr = output == BakeOutput::Exr;
  return encodeMap(r.map, r.resolution, exr ? ImageFormat::Exr : ImageFormat::Png, exr ? 32 : pngBitDepth, r.channels);
}

std::vector<uint8_t> modelWithBakes(const std::vector<uint8_t>& input, const std::string& name, const FileResolver& files,
                                    const Model& model, const std::vector<MaterialBake>& bakes, Warnings& warnings) {
  return glbWithThickness(input, name, files, model, attachmentsOf(bakes), warnings);
}

}  // namespace lucent
