#include "fuzz_targets.h"

#include <httplib.h>

#include "service/problem.h"
#include "service/service_request.h"

namespace lucent::fuzz {
namespace {

// The request bytes as a connection would deliver them; what the server writes is dropped.
class MemoryStream final : public httplib::Stream {
 public:
  MemoryStream(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  bool is_readable() const override { return at_ < size_; }
  bool is_writable() const override { return true; }
  ssize_t read(char* ptr, size_t size) override {
    const size_t n = std::min(size, size_ - at_);
    std::memcpy(ptr, data_ + at_, n);
    at_ += n;
    return static_cast<ssize_t>(n);
  }
  ssize_t write(const char*, size_t size) override { return static_cast<ssize_t>(size); }
  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    ip = "127.0.0.1";
    port = 1;
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override { get_remote_ip_and_port(ip, port); }
  socket_t socket() const override { return INVALID_SOCKET; }

 private:
  const uint8_t* data_;
  size_t size_, at_ = 0;
};

// The render and bake routes with the service's request mapping and nothing behind it.
class RequestParsingServer : public httplib::Server {
 public:
  RequestParsingServer() {
    set_payload_max_length(1 << 20);
    auto map = [this](const httplib::Request& req, httplib::Response&) {
      try {
        serviceRequestFrom(req, limits_);
      } catch (const InputError&) {
      } catch (const HttpProblem&) {
      }
    };
    Post("/v1/render", map);
    Post("/v1/bake", map);
  }
  void feed(const uint8_t* data, size_t size) {
    MemoryStream stream(data, size);
    bool closed = false;
    process_request(stream, true, closed, nullptr);
  }

 private:
  ServiceLimits limits_;
};

}  // namespace

void requestParser(const uint8_t* data, size_t size) {
  static RequestParsingServer server;
  server.feed(data, size);
}

}  // namespace lucent::fuzz
