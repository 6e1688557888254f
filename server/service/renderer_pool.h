#pragma once
// RendererPool: a Renderer, each a Vulkan device of its own, for every worker of the service:
// the first made with the pool, the others when first needed. A frame cannot be stopped once it is submitted (a Vulkan submission
// runs to its end, past any deadline), and with one renderer for every worker a 4096^2 frame
// made every render of the next 12 s a 504: now it holds its own worker's renderer alone, and
// the other workers render on. A request takes the free renderer that drew its model last (its
// GPU scene and textures resident there), else any free one.
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "gpu/renderer.h"

namespace lucent {

class RendererPool {
 public:
  RendererPool(const RendererOptions& options, size_t count);

  // A renderer held until the lease ends.
  class Lease {
   public:
    Lease(RendererPool& pool, size_t slot) : pool_(&pool), slot_(slot) {}
    Lease(Lease&& other) noexcept : pool_(other.pool_), slot_(other.slot_) { other.pool_ = nullptr; }
    Lease(const Lease&) = delete;
    ~Lease();
    Renderer& renderer() const;

   private:
    RendererPool* pool_;
    size_t slot_;
  };
  // Waits for a free renderer (none is waited for while there are no more workers than renderers).
  Lease acquire(const void* model);
  size_t made() const;  // renderers made so far
  // What the Vulkan validation layer has said to the renderers made so far (none without it).
  std::vector<std::string> validationMessages() const;

 private:
  struct Slot {
    std::unique_ptr<Renderer> renderer;  // null until first used
    const void* lastModel = nullptr;
    bool busy = false;
  };
  RendererOptions options_;
  mutable std::mutex mutex_;
  std::condition_variable freed_;
  std::vector<Slot> slots_;
};

}  // namespace lucent
