#pragma once
// Process-wide settings that lavapipe renders best with. Each changes the whole process
// (glibc's allocator, the environment Mesa reads), so no library call makes them behind its
// caller's back: a program's main(), or the command it runs, sets them once before any thread
// starts and before the first Renderer exists.
#include <string>

namespace lucent {

// glibc keeps freed frame memory instead of returning it to the kernel every frame.
void keepFreedFrameMemory();

// Mesa's on-disk shader cache in `directory` (made if missing), unless MESA_SHADER_CACHE_DIR
// is already set: the first frame of a new process then compiles nothing it compiled before.
void useMesaShaderCache(const std::string& directory);

// Whether LUCENT_VALIDATION asks for the Vulkan validation layer (set, and not "0").
bool validationFromEnvironment();

}  // namespace lucent
