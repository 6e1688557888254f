#include "image/image_codec.h"

#include <dlfcn.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace lucent {
namespace {

std::vector<std::string> candidates() {
  std::vector<std::string> paths;
  if (const char* env = std::getenv("LUCENT_IMAGE_CODEC")) paths.emplace_back(env);
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) paths.push_back((exe.parent_path() / "liblucent_image_codec.so").string());
  paths.emplace_back(LUCENT_IMAGE_CODEC_BUILD_PATH);
  return paths;
}

void* load() {
  std::string tried;
  for (const std::string& path : candidates()) {
    // RTLD_LOCAL: OpenImageIO's libraries stay out of the global symbol scope.
    if (void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL)) {
      if (dlsym(module, kWriteImageSymbol) && dlsym(module, kReadImageSymbol)) return module;
      tried += path + ": no " + kWriteImageSymbol + " or " + kReadImageSymbol + "; ";
    } else {
      tried += std::string(dlerror()) + "; ";
    }
  }
  throw std::runtime_error("cannot load the image codec module (" + tried + ")");
}

void* codecModule() {
  static void* const module = load();
  return module;
}

}  // namespace

WriteImageFunction imageWriter() { return reinterpret_cast<WriteImageFunction>(dlsym(codecModule(), kWriteImageSymbol)); }

ReadImageFunction imageReader() { return reinterpret_cast<ReadImageFunction>(dlsym(codecModule(), kReadImageSymbol)); }

}  // namespace lucent
