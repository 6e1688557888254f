#pragma once
// A real `lucent serve` on an ephemeral loopback port, started for a test and stopped
// with SIGTERM; its stderr (the request log) is kept for the test to read.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <httplib.h>

extern char** environ;

namespace lucent::e2e {

class ServerProcess {
 public:
  explicit ServerProcess(std::vector<std::string> flags, const std::string& cacheDir) {
    const std::string tag = std::to_string(::getpid()) + "-" + std::to_string(counter()++);
    stdout_ = (std::filesystem::temp_directory_path() / ("lucent-serve-" + tag + ".out")).string();
    stderr_ = (std::filesystem::temp_directory_path() / ("lucent-serve-" + tag + ".err")).string();
    std::vector<std::string> args = {LUCENT_BINARY, "serve", "--port", "0", "--cache-dir", cacheDir};
    args.insert(args.end(), flags.begin(), flags.end());
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, stdout_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, 2, stderr_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (posix_spawn(&pid_, LUCENT_BINARY, &actions, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
    // The first line of stdout names the port (allow a minute: CI runs two suites at once).
    for (int i = 0; i < 6000 && port_ == 0 && pid_ > 0; ++i) {
      std::ifstream in(stdout_);
      std::string line;
      if (std::getline(in, line) && line.find("listening on") != std::string::npos)
        port_ = std::stoi(line.substr(line.rfind(':') + 1));
      else if (reaped())
        break;  // it died before listening: its log says why
      else
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  ~ServerProcess() {
    if (pid_ > 0 && !stopped_) {
      ::kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    std::filesystem::remove(stdout_);
    std::filesystem::remove(stderr_);
  }

  int port() const { return port_; }
  pid_t pid() const { return pid_; }
  httplib::Client client() const {
    httplib::Client c("127.0.0.1", port_);
    c.set_read_timeout(120, 0);
    c.set_write_timeout(60, 0);
    return c;
  }
  // SIGTERM, then the exit status (-1 if it did not exit within the timeout). Once it has
  // exited, the same status again.
  int terminate(int timeoutSeconds = 60) {
    if (stopped_) return exitStatus_;
    ::kill(pid_, SIGTERM);
    for (int i = 0; i < timeoutSeconds * 100; ++i) {
      if (reaped()) return exitStatus_;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return -1;
  }
  std::string log() const {
    std::ifstream in(stderr_);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  // Resident memory of the process, from /proc.
  long residentKb() const {
    std::ifstream in("/proc/" + std::to_string(pid_) + "/status");
    std::string key;
    long value = 0;
    while (in >> key) {
      if (key == "VmRSS:") {
        in >> value;
        return value;
      }
      in.ignore(1 << 20, '\n');
    }
    return 0;
  }

 private:
  // Whether the process has exited (its status then kept in exitStatus_).
  bool reaped() {
    int status = 0;
    if (stopped_ || waitpid(pid_, &status, WNOHANG) != pid_) return stopped_;
    stopped_ = true;
    exitStatus_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return true;
  }
  static int& counter() {
    static int n = 0;
    return n;
  }
  pid_t pid_ = -1;
  int port_ = 0;
  bool stopped_ = false;
  int exitStatus_ = -1;
  std::string stdout_, stderr_;
};

}  // namespace lucent::e2e
