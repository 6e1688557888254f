#include "deadline_server.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include "socket_wait.h"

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
    if (expired_ || !is_readable()) {
      expired_ = expired_ || Clock::now() >= deadline_;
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
  uint64_t used = bodiesInFlight_;
  do {
    if (used != 0 && used + bytes > limits_.bodiesInFlightBytes) return false;
  } while (!bodiesInFlight_.compare_exchange_weak(used, used + bytes));
  ticket_->reservedBytes += bytes;
  return true;
}

void DeadlineServer::closeAfterResponse() { ticket_->close = true; }

bool DeadlineServer::awaitRequest(socket_t sock) const {
  // A server being stopped lets its idle connections go at once.
  return waitFor(sock, POLLIN, Clock::now() + limits_.keepAliveTimeout, [this] { return svr_sock_ != INVALID_SOCKET; });
}

bool DeadlineServer::process_and_close_socket(socket_t sock) {
  DeadlineStream stream(sock, limits_);
  bool ok = false;
  // As httplib's own loop: up to keep_alive_max_count_ requests, each awaited for at most the
  // keep-alive timeout, while the server runs.
  for (size_t left = keep_alive_max_count_; left > 0 && awaitRequest(sock); --left) {
    stream.startRequest();
    RequestTicket ticket;
    ticket_ = &ticket;
    bool closed = false;
    ok = process_request(stream, left == 1, closed, nullptr);
    ticket_ = nullptr;
    bodiesInFlight_ -= ticket.reservedBytes;
    if (!ok || closed || ticket.close || stream.expired()) break;
  }
  ::shutdown(sock, SHUT_RDWR);
  ::close(sock);
  return ok;
}

}  // namespace lucent
