// The Foxglove ws-protocol pieces (mission_server/foxglove/src/ws_protocol.h), byte by byte
// against docs/spec.md of foxglove/ws-protocol.
#include "ws_protocol.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace swima::foxglove::protocol {
namespace {

TEST(WsProtocol, ServerInfoHasTheTimeCapabilityOnly) {
  const auto j = nlohmann::json::parse(ServerInfoJson("swima", "42"));
  EXPECT_EQ(j["op"], "serverInfo");
  EXPECT_EQ(j["name"], "swima");
  EXPECT_EQ(j["capabilities"], nlohmann::json::array({"time"}));
  EXPECT_EQ(j["sessionId"], "42");
}

TEST(WsProtocol, AdvertiseNumbersChannelsFromOne) {
  const std::vector<WsChannel> channels = {
      {"/swarm/clock", "cdr", "swarm_msgs/msg/Clock", "ros2msg", "float64 time_s\n"},
      {"/swarm/step_ack", "cdr", "swarm_msgs/msg/StepAck", "ros2msg", "uint64 step\n"}};
  const auto j = nlohmann::json::parse(AdvertiseJson(channels));
  EXPECT_EQ(j["op"], "advertise");
  ASSERT_EQ(j["channels"].size(), 2u);
  EXPECT_EQ(j["channels"][0]["id"], 1);
  EXPECT_EQ(j["channels"][1]["id"], 2);
  EXPECT_EQ(j["channels"][1]["topic"], "/swarm/step_ack");
  EXPECT_EQ(j["channels"][1]["encoding"], "cdr");
  EXPECT_EQ(j["channels"][1]["schemaName"], "swarm_msgs/msg/StepAck");
  EXPECT_EQ(j["channels"][1]["schemaEncoding"], "ros2msg");
  EXPECT_EQ(j["channels"][1]["schema"], "uint64 step\n");
}

TEST(WsProtocol, MessageDataIsOpcodeSubscriptionTimePayloadLittleEndian) {
  const uint8_t payload[] = {0x00, 0x01, 0x00, 0x00, 0xab};  // a CDR header and one byte
  const std::string f = MessageDataFrame(0x04030201u, 0x0c0b0a0908070605ull, payload, 5);
  const std::string want = std::string("\x01\x01\x02\x03\x04\x05\x06\x07\x08\x09\x0a\x0b\x0c", 13) +
                           std::string("\x00\x01\x00\x00\xab", 5);
  EXPECT_EQ(f, want);
}

TEST(WsProtocol, TimeFrameIsOpcodeTwoAndNanoseconds) {
  EXPECT_EQ(TimeFrame(1'500'000'000ull), std::string("\x02\x00\x2f\x68\x59\x00\x00\x00\x00", 9));
}

TEST(WsProtocol, StatusCarriesLevelAndMessage) {
  const auto j = nlohmann::json::parse(StatusJson(StatusLevel::kError, "bad \xff byte"));
  EXPECT_EQ(j["op"], "status");
  EXPECT_EQ(j["level"], 2);
  EXPECT_TRUE(j["message"].get<std::string>().starts_with("bad "));  // invalid UTF-8 replaced
}

TEST(WsProtocol, ParsesSubscribeAndUnsubscribe) {
  const ClientRequest s = ParseClientText(
      R"({"op":"subscribe","subscriptions":[{"id":0,"channelId":3},{"id":7,"channelId":5}]})");
  ASSERT_EQ(s.kind, ClientRequest::Kind::kSubscribe);
  EXPECT_EQ(s.subscribe, (std::vector<std::pair<uint32_t, uint32_t>>{{0, 3}, {7, 5}}));
  const ClientRequest u = ParseClientText(R"({"op":"unsubscribe","subscriptionIds":[0,1]})");
  ASSERT_EQ(u.kind, ClientRequest::Kind::kUnsubscribe);
  EXPECT_EQ(u.unsubscribe, (std::vector<uint32_t>{0, 1}));
}

TEST(WsProtocol, NamesWhatIsWrongWithABadRequest) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"}{", "not JSON"},
      {"[1,2]", "not a JSON object"},
      {R"({"op":3})", "no string 'op'"},
      {R"({"op":"getParameters"})", "unsupported op 'getParameters'"},
      {R"({"op":"subscribe"})", "'subscriptions' is not an array"},
      {R"({"op":"subscribe","subscriptions":[{"id":-1,"channelId":1}]})", "u32"},
      {R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":4294967296}]})", "u32"},
      {R"({"op":"subscribe","subscriptions":[{"id":1.5,"channelId":1}]})", "u32"},
      {R"({"op":"subscribe","subscriptions":[7]})", "u32"},
      {R"({"op":"unsubscribe","subscriptionIds":["a"]})", "u32"},
      {std::string(20000, '[') + std::string(20000, ']'), "not a JSON object"},
  };
  for (const auto& [text, why] : cases) {
    const ClientRequest r = ParseClientText(text);
    EXPECT_EQ(r.kind, ClientRequest::Kind::kInvalid) << text.substr(0, 60);
    EXPECT_NE(r.error.find(why), std::string::npos) << r.error;
  }
}

TEST(WsProtocol, SubscriptionsApplyValidEntriesAndReportTheRest) {
  Subscriptions subs(3);  // channel ids 1..3
  ClientRequest r;
  r.kind = ClientRequest::Kind::kSubscribe;
  r.subscribe = {{10, 1}, {11, 0}, {12, 4}, {10, 2}, {13, 1}, {14, 3}};
  const auto errors = subs.Apply(r);
  ASSERT_EQ(errors.size(), 4u);
  EXPECT_EQ(errors[0], "subscribe: unknown channel id 0");
  EXPECT_EQ(errors[1], "subscribe: unknown channel id 4");
  EXPECT_EQ(errors[2], "subscribe: subscription id 10 is in use");
  EXPECT_EQ(errors[3], "subscribe: channel 1 is already subscribed");
  EXPECT_EQ(subs.entries(), (std::vector<std::pair<uint32_t, std::size_t>>{{10, 0}, {14, 2}}));

  ClientRequest u;
  u.kind = ClientRequest::Kind::kUnsubscribe;
  u.unsubscribe = {10, 99};
  EXPECT_EQ(subs.Apply(u), std::vector<std::string>{"unsubscribe: unknown subscription id 99"});
  EXPECT_EQ(subs.entries(), (std::vector<std::pair<uint32_t, std::size_t>>{{14, 2}}));
  // an id is free again after its unsubscribe
  ClientRequest again;
  again.subscribe = {{10, 1}};
  EXPECT_TRUE(subs.Apply(again).empty());
}

}  // namespace
}  // namespace swima::foxglove::protocol
