#include "limited_socket_stream.h"

#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace swima::web::detail {

namespace {

// poll() for one fd, retried on EINTR; returns revents (0 on timeout, -1 on error)
int PollOne(socket_t fd, short events, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    pollfd p{fd, events, 0};
    const int n = ::poll(&p, 1, static_cast<int>(std::max<std::int64_t>(0, left.count())));
    if (n > 0) return p.revents;
    if (n == 0) return 0;
    if (errno != EINTR) return -1;
  }
}

void AddressOf(const sockaddr_storage& addr, socklen_t len, std::string& ip, int& port) {
  char host[NI_MAXHOST] = {};
  char serv[NI_MAXSERV] = {};
  if (::getnameinfo(reinterpret_cast<const sockaddr*>(&addr), len, host, sizeof host, serv,
                    sizeof serv, NI_NUMERICHOST | NI_NUMERICSERV) == 0) {
    ip = host;
    port = std::atoi(serv);
  }
}

}  // namespace

bool WaitReadable(socket_t fd, std::chrono::milliseconds timeout) {
  return PollOne(fd, POLLIN, timeout) > 0;
}

LimitedSocketStream::LimitedSocketStream(socket_t fd, Timeouts timeouts)
    : fd_(fd), timeouts_(timeouts) {}

void LimitedSocketStream::BeginRequest(std::size_t head_bytes, std::size_t body_bytes,
                                       std::chrono::milliseconds time_limit) {
  in_head_ = true;
  head_end_matched_ = 0;
  head_left_ = head_bytes;
  body_left_ = body_bytes;
  deadline_ = std::chrono::steady_clock::now() + time_limit;
}

bool LimitedSocketStream::is_readable() const {
  return HasBufferedBytes() || PollOne(fd_, POLLIN, timeouts_.read) > 0;
}

bool LimitedSocketStream::is_writable() const {
  const int revents = PollOne(fd_, POLLOUT, timeouts_.write);
  if (revents <= 0 || (revents & (POLLERR | POLLHUP | POLLNVAL)) != 0) return false;
  // a peer that closed its side is gone for a stream (a pipelined request keeps it alive)
  char probe = 0;
  const ssize_t n = ::recv(fd_, &probe, 1, MSG_PEEK | MSG_DONTWAIT);
  return !(n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR));
}

ssize_t LimitedSocketStream::read(char* ptr, size_t size) {
  if (limit_exceeded_) return -1;
  if (size == 0) return 0;
  if ((in_head_ ? head_left_ : body_left_) == 0) {
    limit_exceeded_ = true;
    return -1;
  }
  if (!HasBufferedBytes()) {
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline_) {
      limit_exceeded_ = true;
      return -1;
    }
    const auto to_deadline = std::chrono::duration_cast<std::chrono::milliseconds>(deadline_ - now);
    const int revents = PollOne(fd_, POLLIN, std::min(timeouts_.read, to_deadline));
    if (revents <= 0) {
      if (std::chrono::steady_clock::now() >= deadline_) limit_exceeded_ = true;
      return -1;
    }
    ssize_t n = 0;
    do {
      n = ::recv(fd_, buffer_, sizeof buffer_, MSG_DONTWAIT);
    } while (n < 0 && errno == EINTR);
    if (n <= 0) return n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK) ? -1 : n;
    begin_ = 0;
    end_ = static_cast<std::size_t>(n);
  }
  std::size_t n = std::min({size, end_ - begin_, in_head_ ? head_left_ : body_left_});
  if (in_head_) {
    // stop at the blank line: what follows is the body, with its own budget
    static constexpr char kHeadEnd[] = "\r\n\r\n";
    for (std::size_t i = 0; i < n; ++i) {
      const char c = buffer_[begin_ + i];
      head_end_matched_ = c == kHeadEnd[head_end_matched_] ? head_end_matched_ + 1
                          : c == '\r'                      ? 1
                                                           : 0;
      if (head_end_matched_ == 4) {
        in_head_ = false;
        n = i + 1;
        break;
      }
    }
    head_left_ -= n;
  } else {
    body_left_ -= n;
  }
  std::memcpy(ptr, buffer_ + begin_, n);
  begin_ += n;
  return static_cast<ssize_t>(n);
}

ssize_t LimitedSocketStream::write(const char* ptr, size_t size) {
  const int revents = PollOne(fd_, POLLOUT, timeouts_.write);
  if (revents <= 0 || (revents & (POLLERR | POLLNVAL)) != 0) return -1;
  ssize_t n = 0;
  do {
    n = ::send(fd_, ptr, size, MSG_NOSIGNAL | MSG_DONTWAIT);
  } while (n < 0 && errno == EINTR);
  if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return 0;  // caller loops
  return n;
}

void LimitedSocketStream::get_remote_ip_and_port(std::string& ip, int& port) const {
  sockaddr_storage addr{};
  socklen_t len = sizeof addr;
  if (::getpeername(fd_, reinterpret_cast<sockaddr*>(&addr), &len) == 0) {
    AddressOf(addr, len, ip, port);
  }
}

void LimitedSocketStream::get_local_ip_and_port(std::string& ip, int& port) const {
  sockaddr_storage addr{};
  socklen_t len = sizeof addr;
  if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &len) == 0) {
    AddressOf(addr, len, ip, port);
  }
}

}  // namespace swima::web::detail
