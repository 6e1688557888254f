#include "service/idle_connections.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <stdexcept>
#include <unordered_map>

namespace lucent {
namespace {

void closeSocket(int fd) {
  ::shutdown(fd, SHUT_RDWR);
  ::close(fd);
}

}  // namespace

IdleConnections::IdleConnections(size_t capacity, std::function<void(int, size_t)> ready, std::function<bool()> running)
    : capacity_(capacity), ready_(std::move(ready)), running_(std::move(running)) {
  if (::pipe2(wake_, O_CLOEXEC | O_NONBLOCK) != 0) throw std::runtime_error("cannot make the idle connections' wake-up pipe");
  thread_ = std::thread([this] { poll(); });
}

IdleConnections::~IdleConnections() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  [[maybe_unused]] const ssize_t woke = ::write(wake_[1], "x", 1);
  thread_.join();
  closeAll();
  ::close(wake_[0]);
  ::close(wake_[1]);
}

void IdleConnections::add(int fd, size_t requestsLeft, Clock::time_point deadline) {
  {
    std::lock_guard lock(mutex_);
    if (connections_.size() >= capacity_) {
      closeSocket(connections_.front().fd);
      connections_.erase(connections_.begin());
    }
    connections_.push_back({fd, requestsLeft, deadline});
  }
  [[maybe_unused]] const ssize_t woke = ::write(wake_[1], "x", 1);
}

size_t IdleConnections::held() const {
  std::lock_guard lock(mutex_);
  return connections_.size();
}

void IdleConnections::closeAll() {
  std::lock_guard lock(mutex_);
  for (const Connection& c : connections_) closeSocket(c.fd);
  connections_.clear();
}

// One poll over the wake-up pipe and every held connection, at least every 100 ms so that
// deadlines and the server's stop are seen.
void IdleConnections::poll() {
  std::vector<pollfd> fds;
  for (;;) {
    {
      std::lock_guard lock(mutex_);
      if (stopping_) return;
      fds.assign(1, pollfd{wake_[0], POLLIN, 0});
      for (const Connection& c : connections_) fds.push_back({c.fd, POLLIN, 0});
    }
    ::poll(fds.data(), fds.size(), 100);
    char drained[64];
    while (::read(wake_[0], drained, sizeof drained) > 0) {
    }
    if (!running_()) {
      closeAll();
      continue;
    }
    const auto now = Clock::now();
    std::vector<Connection> readable;
    {
      std::lock_guard lock(mutex_);
      // Connections added since the poll began were not polled: they have no events yet.
      std::unordered_map<int, short> events;
      for (size_t i = 1; i < fds.size(); ++i) events[fds[i].fd] = fds[i].revents;
      std::erase_if(connections_, [&](const Connection& c) {
        if (events[c.fd] & (POLLIN | POLLHUP | POLLERR)) {
          readable.push_back(c);  // a request, or a hang-up that its thread will read as one
          return true;
        }
        if (now < c.deadline) return false;
        closeSocket(c.fd);
        return true;
      });
    }
    for (const Connection& c : readable) {
      try {
        ready_(c.fd, c.requestsLeft);
      } catch (const std::exception&) {  // no memory for the task: this connection is dropped, not the process
        closeSocket(c.fd);
      }
    }
  }
}

}  // namespace lucent
