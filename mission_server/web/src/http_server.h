// httplib::Server whose connections run through LimitedSocketStream (see there why).
#pragma once

#include <httplib.h>

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>

namespace swima::web::detail {

struct ConnectionLimits {
  std::size_t head_bytes = 32 * 1024;             // request line + headers, per request
  std::size_t body_bytes = 64 * 1024;             // body as sent (chunk framing included)
  std::chrono::milliseconds request_time{10000};  // to receive one whole request
  std::chrono::milliseconds idle_time{2000};      // keep-alive: wait this long for the next one
  std::chrono::milliseconds io_timeout{5000};     // any single wait to read or to write
  std::size_t requests_per_connection = 100;
};

class HttpServer final : public httplib::Server {
 public:
  explicit HttpServer(const ConnectionLimits& limits);

  // Says whether the router will read this request's body. A request that carries a body
  // (Content-Length > 0 or Transfer-Encoding) the policy refuses is answered without reading
  // it (by the pre-routing handler: 404, 405, 413, ...) and its connection closed afterwards,
  // so the unread bytes are never taken for the next request. Without a policy every body
  // is read.
  using BodyPolicy = std::function<bool(const httplib::Request&)>;
  void SetBodyPolicy(BodyPolicy policy) { body_policy_ = std::move(policy); }

  // Connections closed because a request went past its byte budget or time limit.
  std::uint64_t ConnectionsCut() const { return connections_cut_.load(); }

 private:
  // httplib calls this (virtually) for every accepted socket, on a worker thread.
  bool process_and_close_socket(socket_t sock) override;

  ConnectionLimits limits_;
  BodyPolicy body_policy_;
  std::atomic<std::uint64_t> connections_cut_{0};
};

}  // namespace swima::web::detail
