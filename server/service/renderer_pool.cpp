#include "service/renderer_pool.h"

#include <algorithm>

namespace lucent {

// The first renderer is made at once: a service that cannot make a device says so when it
// starts, not on its first request.
RendererPool::RendererPool(const RendererOptions& options, size_t count) : options_(options), slots_(std::max<size_t>(count, 1)) {
  slots_[0].renderer = std::make_unique<Renderer>(options_);
}

RendererPool::Lease RendererPool::acquire(const void* model) {
  std::unique_lock lock(mutex_);
  const auto freeSlot = [&](auto&& also) {
    return std::find_if(slots_.begin(), slots_.end(), [&](const Slot& s) { return !s.busy && also(s); });
  };
  auto slot = slots_.end();
  freed_.wait(lock, [&] {
    slot = freeSlot([&](const Slot& s) { return s.renderer && s.lastModel == model; });  // its model resident
    if (slot == slots_.end()) slot = freeSlot([](const Slot& s) { return s.renderer != nullptr; });
    if (slot == slots_.end()) slot = freeSlot([](const Slot&) { return true; });
    return slot != slots_.end();
  });
  slot->busy = true;
  slot->lastModel = model;
  const size_t index = static_cast<size_t>(slot - slots_.begin());
  Lease lease(*this, index);  // given back if making the renderer throws
  if (!slot->renderer) {
    lock.unlock();  // a device takes a while to make: the other slots stay usable meanwhile
    auto made = std::make_unique<Renderer>(options_);
    lock.lock();
    slots_[index].renderer = std::move(made);
  }
  return lease;
}

size_t RendererPool::made() const {
  std::lock_guard lock(mutex_);
  return std::count_if(slots_.begin(), slots_.end(), [](const Slot& s) { return s.renderer != nullptr; });
}

std::vector<std::string> RendererPool::validationMessages() const {
  std::lock_guard lock(mutex_);
  std::vector<std::string> all;
  for (const Slot& s : slots_)
    if (s.renderer) {
      const std::vector<std::string> said = s.renderer->validationMessages();
      all.insert(all.end(), said.begin(), said.end());
    }
  return all;
}

RendererPool::Lease::~Lease() {
  if (!pool_) return;
  {
    std::lock_guard lock(pool_->mutex_);
    pool_->slots_[slot_].busy = false;
  }
  pool_->freed_.notify_one();
}

Renderer& RendererPool::Lease::renderer() const {
  std::lock_guard lock(pool_->mutex_);
  return *pool_->slots_[slot_].renderer;
}

}  // namespace lucent
