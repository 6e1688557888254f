#include "gpu/process_settings.h"

#include <malloc.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace lucent {

// lavapipe runs a frame on the CPU with heap memory: llvmpipe's bins and the draw module's
// vertex buffers, tens of MB that are freed at the end of every frame. glibc hands a freed
// heap top above 128 KiB back to the kernel (madvise), and the next frame faults every page
// in again: on the 144k-triangle bunny that is ~7 ms of the G-buffer pass. Keeping up to
// 256 MiB of freed heap per arena costs at most that much resident memory. Setting the trim
// threshold freezes glibc's sliding mmap threshold, so that is set too, to its largest value
// (32 MiB on 64-bit): without it every block over 128 KiB (an image being encoded) is mapped
// and faulted in afresh.
void keepFreedFrameMemory() {
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
}

void useMesaShaderCache(const std::string& directory) {
  if (directory.empty() || std::getenv("MESA_SHADER_CACHE_DIR")) return;
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (!ec) setenv("MESA_SHADER_CACHE_DIR", directory.c_str(), 1);
}

bool validationFromEnvironment() {
  const char* v = std::getenv("LUCENT_VALIDATION");
  return v && *v && std::strcmp(v, "0") != 0;
}

}  // namespace lucent
