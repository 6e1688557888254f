#include "bake_progress.h"

#include <unistd.h>

#include <cstdio>

namespace lucent {

BakeProgress::BakeProgress(bool quiet) : quiet_(quiet), terminal_(::isatty(STDERR_FILENO)) {}

BakeProgress::~BakeProgress() {
  const std::lock_guard lock(mutex_);
  erase();
}

void BakeProgress::operator()(const std::string& label, double fraction) {
  if (quiet_) return;
  const std::lock_guard lock(mutex_);
  if (fraction >= 1) {  // done: the bar goes, and the next bake of this material starts anew
    erase();
    label_.clear();
    return;
  }
  const bool started = label != label_;
  label_ = label;
  if (!terminal_) {
    if (started) std::fprintf(stderr, "lucent: baking %s\n", label.c_str());
    return;
  }
  const int percent = static_cast<int>(fraction * 100);
  if (!started && percent == shown_) return;
  shown_ = percent;
  const int width = 30, filled = percent * width / 100;
  std::fprintf(stderr, "\rbaking %s [%.*s%*s] %3d%%", label.c_str(), filled, "##############################", width - filled, "", percent);
  std::fflush(stderr);
}

void BakeProgress::erase() {
  if (terminal_ && shown_ >= 0) std::fprintf(stderr, "\r\033[K");
  shown_ = -1;
}

}  // namespace lucent
