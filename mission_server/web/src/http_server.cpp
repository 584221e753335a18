#include "http_server.h"

#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>

#include "limited_socket_stream.h"

namespace swima::web::detail {

namespace {

// Sends FIN after the answer (a 413, say) and reads what the client is still sending for a
// moment before closing: closing with unread bytes would reset the connection, and the
// client could lose the answer.
void LingeringClose(socket_t sock) {
  ::shutdown(sock, SHUT_WR);
  char scratch[4096];
  std::size_t drained = 0;
  for (int slice = 0; slice < 10 && drained < (std::size_t{1} << 20); ++slice) {
    if (!WaitReadable(sock, std::chrono::milliseconds(100))) continue;
    const ssize_t n = ::recv(sock, scratch, sizeof scratch, MSG_DONTWAIT);
    if (n == 0) break;  // the client closed too
    if (n > 0) drained += static_cast<std::size_t>(n);
  }
  ::close(sock);
}

bool CarriesBody(const httplib::Request& req) {
  if (req.has_header("Transfer-Encoding")) return true;
  return req.has_header("Content-Length") && req.get_header_value("Content-Length") != "0";
}

}  // namespace

HttpServer::HttpServer(const ConnectionLimits& limits) : limits_(limits) {
  const auto io_s = std::chrono::duration_cast<std::chrono::seconds>(limits.io_timeout);
  set_read_timeout(io_s.count());
  set_write_timeout(io_s.count());
  set_keep_alive_max_count(limits.requests_per_connection);
  // only what the Keep-Alive header tells clients: the loop below waits idle_time
  set_keep_alive_timeout(std::max<time_t>(
      1, std::chrono::duration_cast<std::chrono::seconds>(limits.idle_time).count()));
}

bool HttpServer::process_and_close_socket(socket_t sock) {
  LimitedSocketStream stream(sock, {limits_.io_timeout, limits_.io_timeout});
  bool ok = false;
  std::size_t left = limits_.requests_per_connection;
  while (left > 0 && svr_sock_ != INVALID_SOCKET) {
    // keep-alive: wait for the next request in short slices so that stop() is seen soon
    bool ready = stream.HasBufferedBytes();
    for (auto waited = std::chrono::milliseconds(0);
         !ready && waited < limits_.idle_time && svr_sock_ != INVALID_SOCKET;
         waited += std::chrono::milliseconds(100)) {
      ready = WaitReadable(sock, std::chrono::milliseconds(100));
    }
    if (!ready || svr_sock_ == INVALID_SOCKET) break;

    stream.BeginRequest(limits_.head_bytes, limits_.body_bytes, limits_.request_time);
    bool connection_closed = false;
    bool unread_body = false;
    const auto setup = [&](httplib::Request& req) {
      unread_body = CarriesBody(req) && body_policy_ && !body_policy_(req);
    };
    ok = process_request(stream, /*close_connection=*/left == 1, connection_closed, setup);
    if (stream.LimitExceeded() || unread_body) {
      if (stream.LimitExceeded()) ++connections_cut_;
      LingeringClose(sock);
      return ok;
    }
    if (!ok || connection_closed) break;
    --left;
  }
  ::shutdown(sock, SHUT_RDWR);
  ::close(sock);
  return ok;
}

}  // namespace swima::web::detail
