#pragma once
// How the command line shows the bakes it runs: on a terminal a bar per material on the status
// line (status_line.h), cleared when done; elsewhere (a pipe, a log) one line when a material's
// bake starts, so that a 25-second bake is not silence; nothing when quiet. Cache hits cast no
// rays and show nothing. Called from the baker's worker threads, whose reports can arrive out of
// order: a bar never goes back, and a bake that has ended stays ended.
#include <mutex>
#include <set>
#include <string>

namespace lucent {

class BakeProgress {
 public:
  explicit BakeProgress(bool quiet) : quiet_(quiet) {}
  ~BakeProgress();
  BakeProgress(const BakeProgress&) = delete;
  BakeProgress& operator=(const BakeProgress&) = delete;

  // `fraction` of material `label`'s rays cast (0..1; 1 ends its bake).
  void operator()(const std::string& label, double fraction);

 private:
  const bool quiet_;
  std::mutex mutex_;
  std::string label_;            // the bake shown
  int percent_ = -1;             // its bar's percentage
  std::set<std::string> ended_;  // bakes done: late reports of their workers are dropped
};

}  // namespace lucent
