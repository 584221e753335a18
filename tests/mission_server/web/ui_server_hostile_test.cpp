// Bytes no HTTP client sends, on raw sockets: the server answers 4xx or closes, and serves
// the next request as usual.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "swima/web/ui_server.h"
#include "web_test_support.h"

namespace swima::web {
namespace {

using test::ClientFor;
using test::FirstStatus;
using test::RawSocket;
using test::TempStaticDir;
using test::TestOptions;

class UiServerHostile : public ::testing::Test {
 protected:
  void SetUp() override {
    server_ = std::make_unique<UiServer>(TestOptions(static_dir_.dir()));
    server_->Start();
    server_->PublishState(nlohmann::json{{"sim_time_s", 1.0}});
  }

  void TearDown() override { ExpectStillServing(); }

  // Sends `bytes` on a fresh connection and returns all the server answered before closing.
  std::string Exchange(const std::string& bytes, bool shutdown_write = true) {
    RawSocket socket(server_->Port());
    EXPECT_TRUE(socket.connected());
    (void)socket.Send(bytes);  // may fail once the server has closed: that is an answer too
    if (shutdown_write) socket.ShutdownWrite();
    return socket.ReadAll();
  }

  // The answer is a 4xx, or nothing (closed).
  static void ExpectRefused(const std::string& answer, const std::string& what) {
    const int status = FirstStatus(answer);
    EXPECT_TRUE(answer.empty() || (status >= 400 && status < 500))
        << what << " -> " << answer.substr(0, 200);
    EXPECT_EQ(answer.find("HTTP/1.1 200"), std::string::npos) << what;
    EXPECT_EQ(answer.find(TempStaticDir::kSecret), std::string::npos) << what;
  }

  void ExpectStillServing() {
    const auto res = ClientFor(*server_)->Get("/api/state");
    ASSERT_TRUE(res) << "the server stopped serving";
    EXPECT_EQ(res->status, 200);
  }

  TempStaticDir static_dir_;
  std::unique_ptr<UiServer> server_;
};

TEST_F(UiServerHostile, GarbageRequestLine) {
  ExpectRefused(Exchange("\x16\x03\x01\x02\x00\x01\x00\x01\xfc\x03\x03garbage\r\n\r\n"),
                "TLS hello");
  ExpectRefused(Exchange("hello there\r\n\r\n"), "two words");
  ExpectRefused(Exchange("GET\r\n\r\n"), "no target");
  ExpectRefused(Exchange("FOO / HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n"), "unknown method");
  ExpectRefused(Exchange("GET / HTTP/9.9\r\nHost: 127.0.0.1\r\n\r\n"), "bad version");
  ExpectRefused(Exchange("PRI * HTTP/2.0\r\n\r\nSM\r\n\r\n"), "HTTP/2 preface");
  ExpectRefused(Exchange(std::string(5000, '\0') + "\r\n\r\n"), "NUL bytes");
  const std::string trace = Exchange("TRACE / HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
  EXPECT_EQ(FirstStatus(trace), 405) << trace;
}

TEST_F(UiServerHostile, AbsoluteAndTraversingTargets) {
  for (const char* target :
       {"http://127.0.0.1/etc/passwd", "/../secret.txt", "/static/%2e%2e/%2e%2e/secret.txt",
        "/static/..%2f..%2fsecret.txt", "//etc/passwd", "/etc/passwd", "*", "/%2e%2e%5csecret.txt",
        "/static/vendor/../../../secret.txt"}) {
    const std::string answer = Exchange(
        std::string("GET ") + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n");
    const int status = FirstStatus(answer);
    EXPECT_TRUE(status == 400 || status == 404) << target << " -> " << answer.substr(0, 200);
    EXPECT_EQ(answer.find(TempStaticDir::kSecret), std::string::npos) << target;
  }
}

TEST_F(UiServerHostile, HundredKilobyteHeaderLine) {
  ExpectRefused(Exchange("GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Big: " + std::string(100000, 'a') +
                         "\r\n\r\n"),
                "100 kB header line");
}

TEST_F(UiServerHostile, HeaderLineThatNeverEnds) {
  // 2 MB without a line end: cut at the head budget (httplib alone would buffer it whole;
  // loopback's socket buffers take the 2 MB either way, so the counter tells)
  RawSocket socket(server_->Port());
  ASSERT_TRUE(socket.Send("GET / HTTP/1.1\r\nX-Endless: "));
  const std::string chunk(64 * 1024, 'z');
  for (int i = 0; i < 32 && socket.Send(chunk); ++i) {
  }
  ExpectRefused(socket.ReadAll(), "endless header line");
  EXPECT_EQ(server_->Stats().connections_cut, 1u);
}

TEST_F(UiServerHostile, ThousandsOfHeaderLines) {
  std::string request = "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\n";
  for (int i = 0; i < 5000; ++i) request += "X-H" + std::to_string(i) + ": v\r\n";
  request += "\r\n";
  ExpectRefused(Exchange(request), "5000 header lines");
}

TEST_F(UiServerHostile, LongRequestUri) {
  ExpectRefused(
      Exchange("GET /" + std::string(20000, 'u') + " HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n"),
      "20 kB URI");
}

TEST_F(UiServerHostile, TruncatedRequest) {
  ExpectRefused(Exchange("GET / HTTP/1.1\r\nHost: 127.0.0.1\r\n"), "headers without their end");
  ExpectRefused(Exchange("GET / HT"), "half a request line");
  ExpectRefused(Exchange("POST /api/control HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: "
                         "application/json\r\nContent-Length: 100\r\n\r\n{\"command\":"),
                "body shorter than Content-Length");
  EXPECT_TRUE(server_->TakeCommands().empty());
}

TEST_F(UiServerHostile, HugeDeclaredBodyIs413WithoutReadingIt) {
  const std::string answer = Exchange(
      "POST /api/control HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
      "Content-Length: 99999999999\r\n\r\n{\"command\": \"pause\"",
      /*shutdown_write=*/false);
  EXPECT_EQ(FirstStatus(answer), 413) << answer.substr(0, 200);
  EXPECT_TRUE(server_->TakeCommands().empty());
}

TEST_F(UiServerHostile, ChunkedBodyOverTheLimit) {
  RawSocket socket(server_->Port());
  ASSERT_TRUE(socket.Send(
      "POST /api/control HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
      "Transfer-Encoding: chunked\r\n\r\n"));
  const std::string chunk = "4000\r\n" + std::string(0x4000, ' ') + "\r\n";  // 16 KiB each
  for (int i = 0; i < 64 && socket.Send(chunk); ++i) {
  }
  (void)socket.Send("0\r\n\r\n");
  socket.ShutdownWrite();
  ExpectRefused(socket.ReadAll(), "1 MiB chunked body");
  EXPECT_TRUE(server_->TakeCommands().empty());
}

TEST_F(UiServerHostile, ChunkedBodyWithinTheLimitIsRead) {
  const std::string body = R"({"command": "kill", "agent_id": 5})";
  char size[16];
  std::snprintf(size, sizeof size, "%zx", body.size());
  const std::string answer = Exchange(
      "POST /api/control HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
      "Transfer-Encoding: chunked\r\nConnection: close\r\n\r\n" +
      std::string(size) + "\r\n" + body + "\r\n0\r\n\r\n");
  EXPECT_EQ(FirstStatus(answer), 202) << answer.substr(0, 200);
  const auto commands = server_->TakeCommands();
  ASSERT_EQ(commands.size(), 1u);
  EXPECT_EQ(commands[0].agent_id, 5u);
}

TEST_F(UiServerHostile, BodyOnARefusedRequestIsNotTakenForTheNextRequest) {
  // refused before its body is read: answered once, then the connection closes, so a body
  // that looks like a request is never answered
  const std::string smuggled = "GET /api/state HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
  const std::string length = "Content-Length: " + std::to_string(smuggled.size()) + "\r\n";
  struct Case {
    std::string head;
    int status;
  };
  for (const Case& c : {
           Case{"POST /nope HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n",
                404},
           Case{"PUT /api/control HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: "
                "application/json\r\n",
                405},
           Case{"POST /api/control HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: text/plain\r\n",
                415},
           Case{"POST /api/control HTTP/1.1\r\nHost: evil.example\r\nContent-Type: "
                "application/json\r\n",
                403},
       }) {
    const std::string answer = Exchange(c.head + length + "\r\n" + smuggled);
    EXPECT_EQ(FirstStatus(answer), c.status) << answer.substr(0, 200);
    EXPECT_EQ(answer.find("HTTP/1.1 200"), std::string::npos) << answer;
  }
}

TEST_F(UiServerHostile, PipelinedRequestsAreAnsweredInOrder) {
  const std::string answer = Exchange(
      "GET /api/state HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n"
      "GET /nope HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n"
      "GET /static/app.js HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n");
  const auto first = answer.find("HTTP/1.1 200");
  const auto second = answer.find("HTTP/1.1 404");
  const auto third = answer.rfind("HTTP/1.1 200");
  ASSERT_NE(first, std::string::npos) << answer;
  ASSERT_NE(second, std::string::npos) << answer;
  EXPECT_LT(first, second);
  EXPECT_LT(second, third);
  EXPECT_NE(answer.find("console.log"), std::string::npos);
}

}  // namespace
}  // namespace swima::web
