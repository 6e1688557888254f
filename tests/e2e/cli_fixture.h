#pragma once
// The real `lucent` binary, run as a user or a thumbnail pipeline runs it, in a fresh
// work directory per test.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "scratch_directory.h"

namespace lucent::e2e {

namespace fs = std::filesystem;

struct Result {
  int status = -1;
  std::string output;  // stdout and stderr
};

inline Result shell(const std::string& command) {
  Result r;
  const std::string cmd = command + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, pipe)) r.output.append(buf, n);
  const int raw = pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

inline Result run(const std::string& args) { return shell(std::string(LUCENT_BINARY) + " " + args); }

// A command line lucent must refuse: exit 2, and a message that says `says`.
struct Refusal {
  std::string args, says;
};

inline void expectRefused(const std::string& command, const std::vector<Refusal>& refusals) {
  for (const Refusal& r : refusals) {
    const Result result = run(command + " " + r.args);
    EXPECT_EQ(result.status, 2) << r.args;
    EXPECT_NE(result.output.find(r.says), std::string::npos) << r.args << "\n" << result.output;
  }
}

class Cli : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name)) << text;
    return path(name);
  }
  static std::string asset(const std::string& rel) { return std::string(LUCENT_ASSETS_DIR) + "/" + rel; }
  // Files in the work directory other than the scene files the test wrote.
  size_t images() const {
    size_t n = 0;
    for (const auto& e : fs::directory_iterator(dir_)) n += e.path().extension() != ".json" && e.path().filename() != "cache";
    return n;
  }
  const test::ScratchDirectory scratch_{"lucent-e2e"};
  const fs::path& dir_ = scratch_.path();
};

}  // namespace lucent::e2e
