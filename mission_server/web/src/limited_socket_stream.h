// One accepted connection as an httplib::Stream, with the limits httplib 0.11 lacks.
//
// httplib 0.11 (Debian 12) rejects a request line over 8192 bytes (414) and a header line
// over 8192 bytes (400), but it reads each line whole before it measures it, accepts any
// number of header lines, skips a declared-too-long body by reading all of it, and reads a
// chunked body without a limit. Here each request may read at most `head_bytes` up to the
// blank line that ends its headers, at most `body_bytes` after it, and must arrive within
// `time_limit`; past any of these read() fails, httplib gives up on the request (answering
// 400 if it was still in the headers) and the connection is closed.
#pragma once

#include <httplib.h>

#include <chrono>
#include <cstddef>
#include <string>

namespace swima::web::detail {

class LimitedSocketStream final : public httplib::Stream {
 public:
  struct Timeouts {
    std::chrono::milliseconds read{5000};   // longest wait for the next bytes
    std::chrono::milliseconds write{5000};  // longest wait for room to send
  };

  LimitedSocketStream(socket_t fd, Timeouts timeouts);

  // Starts the next request on this connection.
  void BeginRequest(std::size_t head_bytes, std::size_t body_bytes,
                    std::chrono::milliseconds time_limit);
  // True once a request read past its budget or its time limit.
  bool LimitExceeded() const { return limit_exceeded_; }
  // Bytes received but not yet read (a pipelined request).
  bool HasBufferedBytes() const { return begin_ < end_; }

  bool is_readable() const override;
  // Room to send within the write timeout and the peer has not closed or reset. Only
  // httplib's content-provider path (the MJPEG stream) asks; a viewer that hung up ends it.
  bool is_writable() const override;
  ssize_t read(char* ptr, size_t size) override;
  ssize_t write(const char* ptr, size_t size) override;
  void get_remote_ip_and_port(std::string& ip, int& port) const override;
  void get_local_ip_and_port(std::string& ip, int& port) const override;
  socket_t socket() const override { return fd_; }

 private:
  socket_t fd_;
  Timeouts timeouts_;
  char buffer_[4096];
  std::size_t begin_ = 0;
  std::size_t end_ = 0;
  bool in_head_ = true;       // before the blank line that ends the headers
  int head_end_matched_ = 0;  // bytes of "\r\n\r\n" matched so far
  std::size_t head_left_ = 0;
  std::size_t body_left_ = 0;
  std::chrono::steady_clock::time_point deadline_;
  bool limit_exceeded_ = false;
};

// Waits until fd has bytes to read (or a hang-up), at most `timeout`. False on timeout or error.
bool WaitReadable(socket_t fd, std::chrono::milliseconds timeout);

}  // namespace swima::web::detail
