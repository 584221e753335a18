// Helpers for the web tests: a throw-away static dir, a started UiServer on an ephemeral
// port of 127.0.0.1, raw sockets for bytes no HTTP client would send.
#pragma once

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <httplib.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <thread>

#include "swima/web/ui_server.h"

namespace swima::web::test {

// A directory laid out like web_ui_static/ (with node_modules/uplot/dist), inside a parent
// that also holds secret.txt: a file the server must never serve.
class TempStaticDir {
 public:
  TempStaticDir() {
    static std::atomic<int> counter{0};
    root_ = std::filesystem::temp_directory_path() /
            ("swima_web_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::create_directories(dir() / "node_modules/uplot/dist");
    Write(root_ / "secret.txt", kSecret);
    Write(dir() / "index.html", "<!doctype html><title>t</title><p>index page</p>");
    Write(dir() / "app.js", "console.log('app');");
    Write(dir() / "style.css", "body { margin: 0; }");
    Write(dir() / "favicon.png", std::string("\x89PNG\r\n\x1a\n", 8) + "fake");
    Write(dir() / "package.json", "{\"name\": \"not served\"}");
    Write(dir() / "node_modules/uplot/dist/uPlot.iife.min.js", "var uPlot = 1;");
    Write(dir() / "node_modules/uplot/dist/uPlot.min.css", ".uplot {}");
  }
  ~TempStaticDir() {
    std::error_code ec;
    std::filesystem::remove_all(root_, ec);
  }
  TempStaticDir(const TempStaticDir&) = delete;
  TempStaticDir& operator=(const TempStaticDir&) = delete;

  std::filesystem::path dir() const { return root_ / "static"; }
  std::filesystem::path root() const { return root_; }

  static void Write(const std::filesystem::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
  }

  static constexpr const char* kSecret = "TOP-SECRET-OUTSIDE-STATIC-DIR";

 private:
  std::filesystem::path root_;
};

inline UiServerOptions TestOptions(const std::filesystem::path& static_dir) {
  UiServerOptions options;
  options.bind_address = "127.0.0.1";
  options.port = 0;
  options.static_dir = static_dir;
  return options;
}

inline std::unique_ptr<httplib::Client> ClientFor(const UiServer& server) {
  auto client = std::make_unique<httplib::Client>("127.0.0.1", server.Port());
  client->set_connection_timeout(5, 0);
  client->set_read_timeout(10, 0);
  client->set_write_timeout(10, 0);
  client->set_url_encode(false);  // send paths byte for byte
  return client;
}

// A connected TCP socket to 127.0.0.1:port, closed on destruction.
class RawSocket {
 public:
  explicit RawSocket(int port, int receive_buffer_bytes = 0) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    if (receive_buffer_bytes > 0) {
      ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &receive_buffer_bytes, sizeof receive_buffer_bytes);
    }
    timeval tv{10, 0};  // no test waits forever on a silent server
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    ::setsockopt(fd_, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(static_cast<std::uint16_t>(port));
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0;
  }
  ~RawSocket() { Close(); }
  RawSocket(const RawSocket&) = delete;
  RawSocket& operator=(const RawSocket&) = delete;

  bool connected() const { return connected_; }

  // Sends all bytes; false once the server closed (no SIGPIPE).
  bool Send(const std::string& bytes) {
    std::size_t sent = 0;
    while (sent < bytes.size()) {
      const ssize_t n = ::send(fd_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
      if (n <= 0) return false;
      sent += static_cast<std::size_t>(n);
    }
    return true;
  }

  void ShutdownWrite() { ::shutdown(fd_, SHUT_WR); }

  // Reads until the server closes, the receive timeout passes or max_bytes arrived.
  std::string ReadAll(std::size_t max_bytes = 1 << 20) {
    std::string out;
    char buffer[4096];
    while (out.size() < max_bytes) {
      const ssize_t n = ::recv(fd_, buffer, sizeof buffer, 0);
      if (n <= 0) break;
      out.append(buffer, static_cast<std::size_t>(n));
    }
    return out;
  }

  // Reads until `text` arrived (true) or the server closed / timed out (false).
  bool ReadUntil(const std::string& text, std::string& out) {
    char buffer[4096];
    while (out.find(text) == std::string::npos) {
      const ssize_t n = ::recv(fd_, buffer, sizeof buffer, 0);
      if (n <= 0) return false;
      out.append(buffer, static_cast<std::size_t>(n));
    }
    return true;
  }

  void Close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  int fd_ = -1;
  bool connected_ = false;
};

// The status code of the first response in `bytes`, or 0 when there is none.
inline int FirstStatus(const std::string& bytes) {
  if (bytes.rfind("HTTP/1.", 0) != 0 || bytes.size() < 12) return 0;
  return std::atoi(bytes.substr(9, 3).c_str());
}

}  // namespace swima::web::test
