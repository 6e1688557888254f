// Encoding a thumbnail, format against format (issue 12): one 512x512 render of a textured model
// (Suzanne, its default thumbnail scene) encoded as PNG, JPEG and WebP by the paths lucent
// uses, and as WebP at each libwebp method and through the OpenImageIO module (the path WebP
// took before libwebp), side by side in one process. Prints the median encode time of N runs
// and the file size of each.
//   build/bench/encode_bench [runs]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/elapsed.h"
#include "core/file_resolver.h"
#include "gltf/gltf_loader.h"
#include "gpu/process_settings.h"
#include "gpu/renderer.h"
#include "image/image_codec.h"
#include "image/image_output.h"
#include "image/webp_encoder.h"
#include "scene/resolved_scene.h"

namespace {

using Clock = std::chrono::steady_clock;

struct Row {
  std::string what;
  double ms;
  size_t bytes;
};

template <typename Encode>
Row measure(const std::string& what, int runs, Encode&& encode) {
  std::vector<double> times;
  size_t bytes = 0;
  for (int i = 0; i < runs; ++i) {
    const auto start = Clock::now();
    bytes = encode().size();
    times.push_back(lucent::msSince(start));
  }
  std::sort(times.begin(), times.end());
  return {what, times[times.size() / 2], bytes};
}

// WebP through the OpenImageIO module, as image_output.cpp wrote it before libwebp.
std::vector<uint8_t> webpThroughOpenImageIo(const lucent::RenderedImage& image, int quality) {
  static const char* names[] = {"R", "G", "B", "A"};
  std::vector<uint8_t> bytes;
  const lucent::ImageWriteRequest request{
      "webp",
      image.width,
      image.height,
      4,
      names,
      image.rgba.data(),
      8,
      quality,
      true,
      false,
      [](void* context, const unsigned char* data, size_t size) { static_cast<std::vector<uint8_t>*>(context)->assign(data, data + size); },
      &bytes};
  char error[1024];
  if (!lucent::imageWriter()(&request, error, sizeof error)) std::fprintf(stderr, "OpenImageIO: %s\n", error);
  return bytes;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace lucent;
  const int runs = argc > 1 ? std::max(3, std::atoi(argv[1])) : 15;
  const std::string model = std::string(LUCENT_ASSETS_DIR) + "/Suzanne/Suzanne.gltf";
  keepFreedFrameMemory();
  useMesaShaderCache((std::filesystem::temp_directory_path() / "lucent-bench" / "mesa").string());
  Renderer renderer;
  Warnings warnings;
  DirectoryResolver files(std::filesystem::path(model).parent_path().string());
  const auto loaded = loadModel(readFile(model), model, files, warnings);
  SceneDescription scene = thumbnailScene("Suzanne.gltf", 512, 512);
  const RenderedFrame image = renderer.render(loaded, resolveScene(scene, *loaded), files);

  std::vector<Row> rows;
  for (const ImageFormat f : {ImageFormat::Png, ImageFormat::Jpeg, ImageFormat::Webp}) {
    scene.output.format = f;
    rows.push_back(
        measure(std::string(formatName(f)) + " (lucent's path)", runs, [&] { return encodeImage(image, scene.output.encoding()); }));
  }
  for (int method = 0; method <= 6; ++method)
    rows.push_back(measure("webp, libwebp method " + std::to_string(method), runs, [&] {
      return encodeWebp({image.rgba.data(), image.width, image.height, 4, scene.output.quality}, method);
    }));
  rows.push_back(measure("webp through OpenImageIO (before)", runs, [&] { return webpThroughOpenImageIo(image, scene.output.quality); }));

  std::printf("encoding a 512x512 thumbnail of Suzanne, quality %d, median of %d runs\n", scene.output.quality, runs);
  std::printf("%-36s %10s %10s %10s\n", "encoder", "ms", "bytes", "ms / png");
  for (const Row& r : rows) std::printf("%-36s %10.2f %10zu %10.2f\n", r.what.c_str(), r.ms, r.bytes, r.ms / rows[0].ms);
}
