// libFuzzer target: bytes as what a client sends on one connection to a real UiServer on
// 127.0.0.1 (request lines, headers, query strings, paths, chunked and JSON bodies, several
// pipelined requests). Through httplib's parser, the project's LimitedSocketStream, Screen
// (Host, path, route, method, Content-Type, Content-Length) and the handlers. Findings: a
// crash or sanitizer report, a 5xx (the exception handler turns a throwing handler into 500),
// an answer that is not HTTP, no answer within 5 s, or a queued command that breaks
// ui_command.h's contract.
//
// One /stream.mjpg viewer is held open by the harness and max_stream_clients is 1, so every
// fuzzed stream request gets its 503 at once instead of a stream that lasts until it hangs up.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "fuzz_support.h"
#include "swima/web/ui_server.h"

using swima::fuzz::Finding;

namespace {

int Connect(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) Finding("socket() failed");
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    Finding("cannot connect to the UiServer");
  }
  return fd;
}

bool SendAll(int fd, const char* p, std::size_t n) {
  while (n > 0) {
    const ssize_t k = ::send(fd, p, n, MSG_NOSIGNAL);
    if (k <= 0) return false;  // the server cut the connection (a limit): fine
    p += k;
    n -= static_cast<std::size_t>(k);
  }
  return true;
}

// Everything the server sends until it closes; nullopt-like flag when it does not within 5 s.
std::string ReadAll(int fd, bool& timed_out) {
  std::string out;
  char buf[8192];
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      timed_out = true;
      return out;
    }
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(left.count())) <= 0) continue;
    const ssize_t k = ::recv(fd, buf, sizeof buf, 0);
    if (k <= 0) return out;  // closed (or reset after a cut)
    out.append(buf, static_cast<std::size_t>(k));
  }
}

struct Harness {
  std::unique_ptr<swima::web::UiServer> server;
  int viewer = -1;

  Harness() {
    swima::web::UiServerOptions o;
    o.port = 0;
    o.max_request_bytes = 4096;
    o.max_stream_clients = 1;
    server = std::make_unique<swima::web::UiServer>(o);
    server->Start();
    server->PublishState(nlohmann::json{{"time_s", 1.5}, {"agents", nlohmann::json::array()}});
    server->PublishFrame({0xff, 0xd8, 0xff, 0xd9}, 1.5);
    viewer = Connect(server->Port());
    const std::string get = "GET /stream.mjpg HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
    SendAll(viewer, get.data(), get.size());
    for (int i = 0; i < 500 && server->Stats().stream_clients_now < 1; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (server->Stats().stream_clients_now < 1)
      Finding("the harness's stream viewer did not start");
  }
  ~Harness() {
    ::close(viewer);
    server.reset();
  }
};

// The status of each answer, walking pipelined answers by Content-Length (a HEAD answer has
// the length but no body: both places are tried). A 5xx other than 503 is a finding.
void CheckAnswers(const std::string& answers) {
  std::size_t at = 0;
  while (at < answers.size()) {
    if (answers.compare(at, 9, "HTTP/1.1 ") != 0 || at + 12 > answers.size()) {
      if (at == 0) Finding("answer is not HTTP: " + answers.substr(0, 200));
      return;  // past a body this walk cannot measure
    }
    const std::string code = answers.substr(at + 9, 3);
    if (code[0] == '5' && code != "503") Finding("server answered " + code + ":\n" + answers);
    const std::size_t head_end = answers.find("\r\n\r\n", at);
    if (head_end == std::string::npos) return;
    std::string head = answers.substr(at, head_end - at);
    for (char& ch : head) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (head.find("transfer-encoding: chunked") != std::string::npos) return;
    std::size_t length = 0;
    if (const auto cl = head.find("content-length: "); cl != std::string::npos) {
      length = std::strtoull(head.c_str() + cl + 16, nullptr, 10);
    }
    const std::size_t next = head_end + 4;
    at = answers.compare(next, 9, "HTTP/1.1 ") == 0 ? next : next + length;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Harness h;
  const int fd = Connect(h.server->Port());
  SendAll(fd, reinterpret_cast<const char*>(data), size);
  ::shutdown(fd, SHUT_WR);
  bool timed_out = false;
  const std::string answers = ReadAll(fd, timed_out);
  ::close(fd);
  if (timed_out) Finding("no end of the answer within 5 s");
  CheckAnswers(answers);
  for (const swima::web::UiCommand& c : h.server->TakeCommands()) {
    if (c.command == "speed" && (!std::isfinite(c.value) || c.value <= 0.0)) {
      Finding("a bad speed reached the command queue");
    }
    if (c.command != "speed" && c.command != "pause" && c.command != "resume" &&
        c.command != "kill") {
      Finding("an unknown command reached the command queue: " + c.command);
    }
  }
  return 0;
}
