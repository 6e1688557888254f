#include "cli/status_line.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>

namespace lucent {

StatusLine& StatusLine::ofStderr() {
  static StatusLine line;
  return line;
}

StatusLine::StatusLine() : terminal_(::isatty(STDERR_FILENO)) {}

void StatusLine::show(const std::string& text) {
  if (!terminal_) return;
  const std::lock_guard lock(mutex_);
  shown_ = text;
  draw();
}

void StatusLine::clear() {
  const std::lock_guard lock(mutex_);
  erase();
  shown_.clear();
}

void StatusLine::printAbove(const std::function<void()>& print) {
  const std::lock_guard lock(mutex_);
  erase();
  print();
  std::cout.flush();
  draw();
}

void StatusLine::erase() {
  if (terminal_ && !shown_.empty()) std::fputs("\r\x1b[K", stderr);
}

void StatusLine::draw() {
  if (terminal_ && !shown_.empty()) std::fprintf(stderr, "\r%s\x1b[K", shown_.c_str());
  std::fflush(stderr);
}

}  // namespace lucent
