#include "cli/bake_progress.h"

#include <cstdio>

#include "cli/status_line.h"

namespace lucent {

BakeProgress::~BakeProgress() {
  if (!label_.empty()) StatusLine::ofStderr().clear();  // a bake that ended by an error
}

void BakeProgress::operator()(const std::string& label, double fraction) {
  if (quiet_) return;
  StatusLine& line = StatusLine::ofStderr();
  const std::lock_guard lock(mutex_);
  if (ended_.count(label)) return;
  if (fraction >= 1) {
    ended_.insert(label);
    label_.clear();
    line.clear();
    return;
  }
  const int percent = static_cast<int>(fraction * 100);
  if (label == label_ && percent <= percent_) return;
  if (label != label_ && !line.onTerminal()) line.printAbove([&] { std::fprintf(stderr, "lucent: baking %s\n", label.c_str()); });
  label_ = label;
  percent_ = percent;
  const int width = 30, filled = percent * width / 100;
  char bar[256];
  std::snprintf(bar, sizeof bar, "baking %s [%.*s%*s] %3d%%", label.c_str(), filled, "##############################", width - filled, "",
                percent);
  line.show(bar);
}

}  // namespace lucent
