#pragma once
// `lucent render` as one pipeline over any number of renders (one, a list of models, a
// manifest's lines): one Vulkan device for all of them, and consecutive renders overlapped.
// While the renderer draws scene i, scenes i+1 and i+2 are read, resolved and baked on their
// own threads and the image of scene i-1 is encoded on another, so the CPU-bound stages hide
// behind the GPU-bound one. A job that fails is reported and the rest go on.
#include <functional>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gpu/renderer.h"
#include "render_request.h"
#include "thickness_bakes.h"

namespace lucent {

struct BatchJob {
  std::string label;                  // names the job in errors and progress: its input, or "MANIFEST:LINE"
  std::string output;                 // the image's path
  std::optional<ImageFormat> format;  // --format; absent: the scene's, else the output's extension, else png
  std::function<LoadedRequest(ModelFiles&, Warnings&)> load;
};

struct BatchOptions {
  bool verbose = false;   // stage timings and bakes of each job on stderr
  bool progress = false;  // a progress line (stderr is a terminal and there are several jobs)
};

// Renders every job; prints each written path on stdout and each failure on stderr. Returns the
// exit status: 0 when every image was written, 2 when those that failed all had invalid input,
// 1 when any failed otherwise (or the Vulkan validation layer spoke).
int renderBatch(const std::vector<BatchJob>& jobs, std::future<std::unique_ptr<Renderer>> startingRenderer, ThicknessBakes& bakes,
                const BatchOptions& options);

}  // namespace lucent
