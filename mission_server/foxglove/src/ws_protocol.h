// The messages of the Foxglove WebSocket protocol (ws-protocol docs/spec.md) this server sends,
// and the client requests it understands, as plain functions over strings and bytes: no
// sockets, so the tests check them byte by byte. Valid C++17 (ws_server.cpp includes it).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "swima/foxglove/ws_server.h"

namespace swima::foxglove::protocol {

enum class StatusLevel { kInfo = 0, kWarning = 1, kError = 2 };
inline constexpr uint8_t kOpMessageData = 0x01;  // server binary opcodes
inline constexpr uint8_t kOpTime = 0x02;
inline constexpr std::size_t kMessageDataHeaderBytes = 1 + 4 + 8;
inline constexpr std::size_t kTimeFrameBytes = 1 + 8;

// The wire id of the channel at `index`, and back (0: no such channel).
inline uint32_t ChannelId(std::size_t index) {
  return static_cast<uint32_t>(index + 1);
}

std::string ServerInfoJson(const std::string& name, const std::string& session_id);
std::string AdvertiseJson(const std::vector<WsChannel>& channels);
std::string StatusJson(StatusLevel level, const std::string& message);

// 0x01 | subscription id (u32 LE) | log time (u64 LE ns) | payload
std::string MessageDataFrame(uint32_t subscription_id, uint64_t log_time_ns, const uint8_t* data,
                             std::size_t size);
// 0x02 | time (u64 LE ns)
std::string TimeFrame(uint64_t time_ns);

// A text frame from a client, parsed: a subscribe (subscriptions: {id, channelId}) or an
// unsubscribe (ids), or an error naming what is wrong with it.
struct ClientRequest {
  enum class Kind { kSubscribe, kUnsubscribe, kInvalid };
  Kind kind = Kind::kInvalid;
  std::vector<std::pair<uint32_t, uint32_t>> subscribe;  // (subscription id, channel id)
  std::vector<uint32_t> unsubscribe;                     // subscription ids
  std::string error;                                     // kInvalid: why
};
ClientRequest ParseClientText(const std::string& text);

// One client's subscriptions: subscription id -> channel index. Apply() takes a parsed request
// and returns the errors to report (unknown channel, id in use, channel already subscribed,
// unknown subscription); the valid entries of a request are applied, the others skipped.
class Subscriptions {
 public:
  explicit Subscriptions(std::size_t channel_count) : channel_count_(channel_count) {}
  std::vector<std::string> Apply(const ClientRequest& request);
  // (subscription id, channel index) pairs, in subscription id order
  const std::vector<std::pair<uint32_t, std::size_t>>& entries() const { return entries_; }

 private:
  std::size_t channel_count_;
  std::vector<std::pair<uint32_t, std::size_t>> entries_;
};

}  // namespace swima::foxglove::protocol
