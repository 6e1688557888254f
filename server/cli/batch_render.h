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
#include "pipeline/render_request.h"
#include "pipeline/sweep_manifest.h"
#include "pipeline/thickness_bakes.h"

namespace lucent {

// Where a job's image goes. A named file (-o, a manifest's output) must end in an image
// format's extension, which is the format: a --format or output.format that names another is
// refused before the model is read (x.tiff, or exr data in x.png). A stem (--out-dir) is
// completed by the format: --format, else output.format, else png.
struct JobOutput {
  std::string path;  // the file, or the stem its format's extension completes
  bool stemOnly = false;
};

// Writes a job's image to its path and says whether the file is written: a turntable's view
// is kept until its last (ViewAssembly). Empty: writeImage, which always writes.
using ImageWriter = std::function<bool(RenderedImage, const OutputDescription&, const std::string& path)>;

struct BatchJob {
  std::string label;  // names the job in errors and progress: its input, or "MANIFEST:LINE"
  JobOutput output;
  std::optional<ImageFormat> format;  // --format
  std::function<LoadedRequest(ModelFiles&, Warnings&, const OutputSettler&)> load;
  ImageWriter write;
};

// The file a job's image goes to, with its format set in `output` (JobOutput's rules);
// InputError at `where` (else the file) when the name and a format asked for disagree.
std::string settleJobOutput(const BatchJob& job, OutputDescription& output, const std::string& where = "");

struct BatchOptions {
  bool verbose = false;       // stage timings and bakes of each job on stderr
  bool quiet = false;         // -q: no progress of any kind (the batch's line on a terminal, the bakes')
  std::string summaryPrefix;  // before the summary line ("shard 2/8: ")
  // When set, a JSONL file of every job, written (by rename) when the batch ends:
  // {"job": LABEL, "output": PATH, "status": "written" | "kept" | "invalid" | "failed", "error": TEXT}
  // ("kept": a turntable's view, held for the one file its last view writes).
  std::string reportPath;
};

// Renders every job; prints each written path on stdout and each failure on stderr. Returns the
// exit status: 0 when every image was written, 2 when those that failed all had invalid input,
// 1 when any failed otherwise (or the Vulkan validation layer spoke).
int renderBatch(const std::vector<BatchJob>& jobs, std::future<std::unique_ptr<Renderer>> startingRenderer, ThicknessBakes& bakes,
                const BatchOptions& options);

}  // namespace lucent
