#pragma once
// How the command line shows the bakes it runs, on stderr: on a terminal a bar per material,
// redrawn in place and erased when done; elsewhere (a pipe, a log) one line when a material's
// bake starts, so that a 25-second bake is not silence; nothing when quiet. Cache hits cast no
// rays and show nothing. Called from the baker's worker threads.
#include <mutex>
#include <string>

namespace lucent {

class BakeProgress {
 public:
  explicit BakeProgress(bool quiet);
  ~BakeProgress();
  BakeProgress(const BakeProgress&) = delete;
  BakeProgress& operator=(const BakeProgress&) = delete;

  // `fraction` of material `label`'s rays cast (0..1; 1 ends its bake).
  void operator()(const std::string& label, double fraction);

 private:
  void erase();

  const bool quiet_, terminal_;
  std::mutex mutex_;
  std::string label_;  // the material shown
  int shown_ = -1;     // its percentage on the bar, -1: no bar drawn
};

}  // namespace lucent
