#pragma once
// A real redis-server (Debian's) on loopback for a test: a port of its own, no persistence;
// stopped (and its data gone) when the object is, or on stop().
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace lucent::test {

class RedisServer {
 public:
  // redis-server cannot be asked for a port of its own (its 0 means no TCP), so it is given
  // one the kernel has just handed out and taken back; should another process take it first,
  // redis-server exits, and it is started again on another.
  RedisServer() {
    for (int attempt = 0; attempt < 5 && pid_ <= 0; ++attempt) {
      port_ = freePort();
      start();
    }
  }
  ~RedisServer() { stop(); }
  RedisServer(const RedisServer&) = delete;
  RedisServer& operator=(const RedisServer&) = delete;

  int port() const { return port_; }
  std::string address() const { return "127.0.0.1:" + std::to_string(port_); }
  // redis-cli's answer to a command, e.g. "SET lucent:bake:k garbage".
  std::string cli(const std::string& command) const {
    std::string out;
    FILE* p = popen(("redis-cli -p " + std::to_string(port_) + " " + command + " 2>&1").c_str(), "r");
    char buf[256];
    while (size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
    pclose(p);
    return out;
  }
  void start() {
    std::vector<std::string> args = {"redis-server", "--port", std::to_string(port_), "--bind", "127.0.0.1",  "--save", "",
                                     "--appendonly", "no",     "--daemonize",         "no",     "--loglevel", "warning"};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (posix_spawnp(&pid_, "redis-server", nullptr, nullptr, argv.data(), environ) != 0) pid_ = -1;
    for (int i = 0; i < 100 && pid_ > 0 && cli("PING").find("PONG") == std::string::npos; ++i) {
      if (waitpid(pid_, nullptr, WNOHANG) == pid_) pid_ = -1;  // it exited: the port was taken
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
  void stop() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }
  bool running() const { return pid_ > 0; }

 private:
  static int freePort() {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t length = sizeof address;
    ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address);
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length);
    ::close(fd);
    return ntohs(address.sin_port);
  }

  int port_ = 0;
  pid_t pid_ = -1;
};

}  // namespace lucent::test
