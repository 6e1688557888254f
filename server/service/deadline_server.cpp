#include "service/deadline_server.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include "pipeline/socket_wait.h"

namespace lucent {
namespace {

using Clock = std::chrono::steady_clock;

// A connection's socket, read and written under the deadline of the phase it is in.
class DeadlineStream final : public httplib::Stream {
 public:
  DeadlineStream(int fd, const ConnectionLimits& limits) : fd_(fd), limits_(limits) {}

  // A new request begins: its line and headers are due within the header timeout.
  void startRequest() {
    deadline_ = Clock::now() + limits_.headerTimeout;
    matched_ = 0;
    inBody_ = false;
  }

  bool is_readable() const override { return waitFor(fd_, POLLIN, deadline_); }
  bool is_writable() const override { return waitFor(fd_, POLLOUT, Clock::now() + limits_.writeTimeout); }

  // Once a phase has run past its deadline the connection is done: httplib would otherwise
  // answer 400 and read the rest of the slow headers as the next request.
  bool expired() const { return expired_; }

  ssize_t read(char* ptr, size_t size) override {
    // A read that cannot go on (the phase's deadline, to the millisecond poll rounds to, or a
    // failed poll) ends the connection.
    if (expired_ || !is_readable()) {
      expired_ = true;
      return -1;
    }
    const ssize_t n = ::recv(fd_, ptr, size, 0);
    if (n > 0 && !inBody_) findHeaderEnd(ptr, static_cast<size_t>(n));
    return n;
  }

  ssize_t write(const char* ptr, size_t size) override {
    if (!is_writable()) return -1;
    return ::send(fd_, ptr, size, MSG_NOSIGNAL);
  }

  void get_remote_ip_and_port(std::string& ip, int& port) const override { address(&getpeername, ip, port); }
  void get_local_ip_and_port(std::string& ip, int& port) const override { address(&getsockname, ip, port); }
  socket_t socket() const override { return fd_; }

 private:
  // The headers end at the first CRLF CRLF; from there the body has its own deadline.
  void findHeaderEnd(const char* bytes, size_t n) {
    static constexpr char kEnd[] = "\r\n\r\n";
    for (size_t i = 0; i < n && !inBody_; ++i) {
      matched_ = bytes[i] == kEnd[matched_] ? matched_ + 1 : bytes[i] == '\r' ? 1 : 0;
      if (matched_ == 4) {
        inBody_ = true;
        deadline_ = Clock::now() + limits_.bodyTimeout;
      }
    }
  }

  using NameFunction = int (*)(int, sockaddr*, socklen_t*);
  void address(NameFunction name, std::string& ip, int& port) const {
    sockaddr_storage addr{};
    socklen_t length = sizeof(addr);
    ip.clear();
    port = 0;
    if (name(fd_, reinterpret_cast<sockaddr*>(&addr), &length) != 0) return;
    char text[INET6_ADDRSTRLEN] = {};
    if (addr.ss_family == AF_INET) {
      const auto* a = reinterpret_cast<const sockaddr_in*>(&addr);
      inet_ntop(AF_INET, &a->sin_addr, text, sizeof(text));
      port = ntohs(a->sin_port);
    } else if (addr.ss_family == AF_INET6) {
      const auto* a = reinterpret_cast<const sockaddr_in6*>(&addr);
      inet_ntop(AF_INET6, &a->sin6_addr, text, sizeof(text));
      port = ntohs(a->sin6_port);
    }
    ip = text;
  }

  int fd_;
  ConnectionLimits limits_;
  Clock::time_point deadline_;
  int matched_ = 0;  // bytes of CRLF CRLF seen in a row
  bool inBody_ = false;
  bool expired_ = false;
};

}  // namespace

thread_local DeadlineServer::RequestTicket* DeadlineServer::ticket_ = nullptr;

bool DeadlineServer::reserveBody(uint64_t bytes) {
  if (bytes == 0) return true;  // health, metrics and every GET: never held back
  uint64_t used = bodiesInFlight_;
  do {
    if (used != 0 && used + bytes > limits_.bodiesInFlightBytes) return false;
  } while (!bodiesInFlight_.compare_exchange_weak(used, used + bytes));
  ticket_->reservedBytes += bytes;
  return true;
}

void DeadlineServer::closeAfterResponse() { ticket_->close = true; }

void DeadlineServer::widenAcceptQueue() { ::listen(svr_sock_, SOMAXCONN); }

// httplib's task queue: a handle to the pool the server owns.
class DeadlineServer::PoolHandle final : public httplib::TaskQueue {
 public:
  explicit PoolHandle(DeadlineServer& server) : server_(server) {}
  void enqueue(std::function<void()> fn) override { server_.toPool(std::move(fn)); }  // refused only after the accept loop ends
  void shutdown() override { server_.shutDownPool(); }

 private:
  DeadlineServer& server_;
};

DeadlineServer::DeadlineServer(const ConnectionLimits& limits, size_t threads) : limits_(limits), threads_(threads) {
  new_task_queue = [this] {
    std::lock_guard lock(poolMutex_);
    pool_ = std::make_unique<httplib::ThreadPool>(threads_);
    return new PoolHandle(*this);
  };
  // A stopping server lets its idle connections go at once.
  idle_ = std::make_unique<IdleConnections>(
      limits_.idleConnections,
      [this](int fd, size_t left) {
        if (!toPool([this, fd, left] { serve(fd, left); })) ::close(fd);
      },
      [this] { return svr_sock_ != INVALID_SOCKET; });
}

DeadlineServer::~DeadlineServer() {
  idle_.reset();
  shutDownPool();
}

bool DeadlineServer::toPool(std::function<void()> task) {
  std::lock_guard lock(poolMutex_);
  if (!pool_ || poolShutDown_) return false;
  pool_->enqueue(std::move(task));
  return true;
}

void DeadlineServer::shutDownPool() {
  {
    std::lock_guard lock(poolMutex_);
    if (!pool_ || poolShutDown_) return;
    poolShutDown_ = true;
  }
  pool_->shutdown();  // runs what it was given, then joins its threads
}

namespace {

// A connection refused with its body unread: the answer is sent, then what the client still
// sends is read and dropped for a moment before the close, since closing a socket with unread
// data resets it, and the client would see the reset instead of the answer.
void closeAfterUnreadBody(int fd) {
  ::shutdown(fd, SHUT_WR);
  const auto until = Clock::now() + std::chrono::milliseconds(250);
  char drained[16384];
  for (size_t total = 0; total < (1u << 20) && waitFor(fd, POLLIN, until);) {
    const ssize_t n = ::recv(fd, drained, sizeof drained, 0);
    if (n <= 0) break;
    total += size_t(n);
  }
  ::close(fd);
}

}  // namespace

bool DeadlineServer::process_and_close_socket(socket_t sock) { return serve(sock, keep_alive_max_count_); }

bool DeadlineServer::serve(socket_t sock, size_t left) {
  DeadlineStream stream(sock, limits_);
  bool ok = true;
  // As httplib's own loop: up to keep_alive_max_count_ requests while the server runs; one whose
  // first byte has not come waits in idle_, for at most the keep-alive timeout, on no thread.
  for (; left > 0 && svr_sock_ != INVALID_SOCKET; --left) {
    if (!readableNow(sock)) {
      idle_->add(sock, left, Clock::now() + limits_.keepAliveTimeout);
      return ok;
    }
    stream.startRequest();
    RequestTicket ticket;
    ticket_ = &ticket;
    bool closed = false;
    ok = process_request(stream, left == 1, closed, nullptr);
    ticket_ = nullptr;
    bodiesInFlight_ -= ticket.reservedBytes;
    if (ticket.close) {
      closeAfterUnreadBody(sock);
      return ok;
    }
    if (!ok || closed || stream.expired()) break;
  }
  ::shutdown(sock, SHUT_RDWR);
  ::close(sock);
  return ok;
}

}  // namespace lucent
