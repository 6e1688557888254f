#pragma once
// The line at the bottom of a terminal that progress redraws in place: a bake's bar, a batch's
// count. Whatever prints while it may be shown prints through printAbove, under the same lock,
// so that no message lands on a half-drawn line and no line is left half-erased, whichever
// thread (the baker's workers, a batch's loaders, its main loop) draws or prints. Nothing is
// drawn when stderr is not a terminal.
#include <functional>
#include <mutex>
#include <string>

namespace lucent {

class StatusLine {
 public:
  static StatusLine& ofStderr();

  bool onTerminal() const { return terminal_; }
  void show(const std::string& text);  // replaces what the line showed
  void clear();
  // Runs `print` (whole lines, to stdout or stderr) with the line cleared, then redraws it.
  void printAbove(const std::function<void()>& print);

 private:
  StatusLine();
  void erase();
  void draw();

  const bool terminal_;
  std::mutex mutex_;
  std::string shown_;
};

}  // namespace lucent
