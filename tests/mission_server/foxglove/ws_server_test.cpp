// WsServer over real sockets, with a minimal RFC 6455 client written here (no second WebSocket
// library): the handshake picks a Foxglove subprotocol or refuses; serverInfo and advertise come
// first; a subscription gets its Message Data frames and Time frames byte-exact; bad requests
// get error statuses and leave the connection usable; a client that never reads loses messages
// (counted) while Publish() keeps returning.
#include "swima/foxglove/ws_server.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

namespace swima::foxglove {
namespace {

std::vector<WsChannel> TwoChannels() {
  return {{"/swarm/clock", "cdr", "swarm_msgs/msg/Clock", "ros2msg", "float64 time_s\n"},
          {"/swarm/step_ack", "cdr", "swarm_msgs/msg/StepAck", "ros2msg", "uint64 step\n"}};
}

int PortOf(const std::string& url) {
  return std::stoi(url.substr(url.rfind(':') + 1));
}

// A blocking RFC 6455 client: enough for these tests.
class RawClient {
 public:
  explicit RawClient(int port) : fd_(socket(AF_INET, SOCK_STREAM, 0)) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    connected_ = connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
    timeval tv{10, 0};  // a broken server fails the test instead of hanging it
    setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  }
  ~RawClient() { close(fd_); }
  RawClient(const RawClient&) = delete;
  RawClient& operator=(const RawClient&) = delete;

  // The HTTP upgrade; returns the response head.
  std::string Handshake(const std::string& subprotocols) {
    std::string req =
        "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
        "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n";
    if (!subprotocols.empty()) req += "Sec-WebSocket-Protocol: " + subprotocols + "\r\n";
    SendAll(req + "\r\n");
    std::string head;
    char c = 0;
    while (head.find("\r\n\r\n") == std::string::npos && recv(fd_, &c, 1, 0) == 1) head += c;
    return head;
  }
  void Send(uint8_t opcode, const std::string& payload) {
    std::string f(1, static_cast<char>(0x80 | opcode));
    const std::size_t n = payload.size();
    if (n < 126) {
      f += static_cast<char>(0x80 | n);
    } else {
      f += static_cast<char>(0x80 | 126);
      f += static_cast<char>((n >> 8) & 0xff);
      f += static_cast<char>(n & 0xff);
    }
    const char mask[4] = {0x12, 0x34, 0x56, 0x78};
    f.append(mask, 4);
    for (std::size_t i = 0; i < n; ++i) f += static_cast<char>(payload[i] ^ mask[i % 4]);
    SendAll(f);
  }
  struct Frame {
    int opcode = -1;  // -1: the connection ended
    std::string payload;
  };
  Frame Read() {
    Frame f;
    uint8_t h[2];
    if (!RecvAll(h, 2)) return f;
    uint64_t n = h[1] & 0x7f;
    if (n >= 126) {
      uint8_t ext[8];
      const int k = n == 126 ? 2 : 8;
      if (!RecvAll(ext, k)) return f;
      n = 0;
      for (int i = 0; i < k; ++i) n = (n << 8) | ext[i];
    }
    f.payload.resize(n);
    if (!RecvAll(f.payload.data(), n)) return f;
    f.opcode = h[0] & 0x0f;
    return f;
  }
  nlohmann::json ReadJson() {
    const Frame f = Read();
    EXPECT_EQ(f.opcode, 1) << "a text frame";
    return nlohmann::json::parse(f.payload, nullptr, false);
  }
  bool connected() const { return connected_; }

 private:
  void SendAll(const std::string& s) {
    std::size_t off = 0;
    while (off < s.size()) {
      const ssize_t k = send(fd_, s.data() + off, s.size() - off, MSG_NOSIGNAL);
      if (k <= 0) return;
      off += static_cast<std::size_t>(k);
    }
  }
  bool RecvAll(void* out, std::size_t n) {
    auto* p = static_cast<char*>(out);
    while (n > 0) {
      const ssize_t k = recv(fd_, p, n, 0);
      if (k <= 0) return false;
      p += k;
      n -= static_cast<std::size_t>(k);
    }
    return true;
  }
  int fd_;
  bool connected_ = false;
};

// a client past the handshake, serverInfo and advertise
std::unique_ptr<RawClient> Open(const WsServer& server) {
  auto c = std::make_unique<RawClient>(PortOf(server.Url()));
  EXPECT_NE(c->Handshake(kSubprotocolV1).find(" 101 "), std::string::npos);
  EXPECT_EQ(c->ReadJson()["op"], "serverInfo");
  EXPECT_EQ(c->ReadJson()["op"], "advertise");
  return c;
}

WsServerOptions AnyPort() {
  WsServerOptions o;
  o.port = 0;
  return o;
}

// the server counts what it handed over on its own thread: wait (bounded) for a count
template <typename Pred>
bool Eventually(Pred pred) {
  for (int i = 0; i < 1000 && !pred(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return pred();
}

TEST(WsServer, PicksAFoxgloveSubprotocolAndSendsServerInfoThenAdvertise) {
  WsServer server(AnyPort(), TwoChannels());
  server.Start();
  RawClient c(PortOf(server.Url()));
  ASSERT_TRUE(c.connected());
  const std::string head = c.Handshake("x.other, foxglove.sdk.v1");
  EXPECT_NE(head.find("101"), std::string::npos) << head;
  EXPECT_NE(head.find("Sec-WebSocket-Protocol: foxglove.sdk.v1"), std::string::npos) << head;
  const auto info = c.ReadJson();
  EXPECT_EQ(info["op"], "serverInfo");
  EXPECT_EQ(info["capabilities"], nlohmann::json::array({"time"}));
  const auto adv = c.ReadJson();
  EXPECT_EQ(adv["op"], "advertise");
  ASSERT_EQ(adv["channels"].size(), 2u);
  EXPECT_EQ(adv["channels"][1]["schemaName"], "swarm_msgs/msg/StepAck");
  EXPECT_EQ(server.Stats().clients_accepted, 1u);
}

TEST(WsServer, RefusesAClientWithoutAFoxgloveSubprotocol) {
  WsServer server(AnyPort(), TwoChannels());
  server.Start();
  for (const char* offered : {"", "chat"}) {
    RawClient c(PortOf(server.Url()));
    const std::string head = c.Handshake(offered);
    EXPECT_NE(head.find(" 400 "), std::string::npos) << head;
  }
  EXPECT_EQ(server.Stats().clients_refused, 2u);
  EXPECT_EQ(server.Stats().clients_accepted, 0u);
}

TEST(WsServer, SubscribedClientGetsMessageDataAndTimeFramesByteExact) {
  WsServer server(AnyPort(), TwoChannels());
  server.Start();
  const auto c = Open(server);
  c->Send(1, R"({"op":"subscribe","subscriptions":[{"id":9,"channelId":2}]})");
  ASSERT_TRUE(Eventually([&] { return server.Subscribed(1); }));
  EXPECT_FALSE(server.Subscribed(0));
  const uint8_t cdr[] = {0x00, 0x01, 0x00, 0x00, 0x2a, 0, 0, 0, 0, 0, 0, 0};
  server.Publish(0, 5, cdr, sizeof cdr);  // channel 1: nobody subscribed
  server.PublishTime(2'000'000'000);
  server.Publish(1, 2'000'000'000, cdr, sizeof cdr);
  const RawClient::Frame t = c->Read();
  EXPECT_EQ(t.opcode, 2);
  EXPECT_EQ(t.payload, std::string("\x02\x00\x94\x35\x77\x00\x00\x00\x00", 9));
  const RawClient::Frame m = c->Read();
  EXPECT_EQ(m.opcode, 2);
  EXPECT_EQ(m.payload.substr(0, 13),
            std::string("\x01\x09\x00\x00\x00\x00\x94\x35\x77\x00\x00\x00\x00", 13));
  EXPECT_EQ(m.payload.substr(13), std::string(reinterpret_cast<const char*>(cdr), sizeof cdr));
  EXPECT_TRUE(Eventually([&] { return server.Stats().messages_sent == 1; }));
}

TEST(WsServer, BadRequestsGetErrorStatusesAndTheConnectionStaysUsable) {
  WsServer server(AnyPort(), TwoChannels());
  server.Start();
  const auto c = Open(server);
  c->Send(1, "garbage");
  c->Send(2, std::string("\x01\xff\xff\xff\xff", 5));  // binary: client publishing is not offered
  c->Send(1, R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":77}]})");
  for (const char* want : {"not JSON", "binary client messages", "unknown channel id 77"}) {
    const auto s = c->ReadJson();
    EXPECT_EQ(s["op"], "status");
    EXPECT_EQ(s["level"], 2);
    EXPECT_NE(s["message"].get<std::string>().find(want), std::string::npos) << s.dump();
  }
  EXPECT_EQ(server.Stats().client_errors, 3u);
  c->Send(1, R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":1}]})");
  ASSERT_TRUE(Eventually([&] { return server.Subscribed(0); }));
  const uint8_t cdr[] = {0, 1, 0, 0};
  server.Publish(0, 7, cdr, sizeof cdr);
  EXPECT_EQ(c->Read().payload.size(), 13u + sizeof cdr);
}

TEST(WsServer, FrameAboveTheLimitClosesOnlyThatConnection) {
  WsServerOptions o = AnyPort();
  o.max_client_message_bytes = 1024;
  WsServer server(o, TwoChannels());
  server.Start();
  const auto big = Open(server);
  big->Send(1, std::string(4096, ' '));
  RawClient::Frame f = big->Read();
  EXPECT_EQ(f.opcode, 8);  // close
  ASSERT_GE(f.payload.size(), 2u);
  EXPECT_EQ((static_cast<uint8_t>(f.payload[0]) << 8) | static_cast<uint8_t>(f.payload[1]), 1009);
  EXPECT_TRUE(Eventually([&] { return server.Stats().connections_cut == 1; }));
  RawClient other(PortOf(server.Url()));
  EXPECT_NE(other.Handshake(kSubprotocolV1).find("101"), std::string::npos);
}

TEST(WsServer, AClientThatNeverReadsLosesMessagesNotThePublisher) {
  WsServerOptions o = AnyPort();
  o.max_queued_bytes_per_client = 64 * 1024;
  WsServer server(o, TwoChannels());
  server.Start();
  const auto c = Open(server);
  c->Send(1, R"({"op":"subscribe","subscriptions":[{"id":0,"channelId":1}]})");
  ASSERT_TRUE(Eventually([&] { return server.Subscribed(0); }));
  // 20,000 messages of 1 KiB = 20 MiB: more than the queue and the kernel's socket buffers hold
  const std::vector<uint8_t> payload(1024, 0x55);
  constexpr uint64_t kMessages = 20000;
  for (uint64_t i = 0; i < kMessages; ++i) server.Publish(0, i, payload.data(), payload.size());
  ASSERT_TRUE(Eventually([&] {
    const WsServerStats s = server.Stats();
    return s.messages_sent + s.messages_dropped == kMessages;
  }));
  EXPECT_GT(server.Stats().messages_dropped, 0u);
  EXPECT_GT(server.Stats().messages_sent, 0u);
}

TEST(WsServer, StartFailsClearlyOnABadAddress) {
  WsServerOptions o = AnyPort();
  o.address = "not-an-address";
  WsServer server(o, TwoChannels());
  EXPECT_THROW(server.Start(), std::runtime_error);
}

}  // namespace
}  // namespace swima::foxglove
