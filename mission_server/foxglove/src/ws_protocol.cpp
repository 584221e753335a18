#include "ws_protocol.h"

#include <algorithm>
#include <nlohmann/json.hpp>

namespace swima::foxglove::protocol {
namespace {

void AppendLe(std::string& out, uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((value >> (8 * i)) & 0xff));
}

// a JSON number that is a whole number in 0..2^32-1
bool AsU32(const nlohmann::json& j, uint32_t& out) {
  if (!j.is_number_unsigned() && !j.is_number_integer()) return false;
  if (j.is_number_integer() && j.get<int64_t>() < 0) return false;
  const uint64_t v = j.get<uint64_t>();
  if (v > 0xffffffffu) return false;
  out = static_cast<uint32_t>(v);
  return true;
}

ClientRequest Invalid(std::string why) {
  ClientRequest r;
  r.error = std::move(why);
  return r;
}

ClientRequest ParseSubscribe(const nlohmann::json& j) {
  const auto it = j.find("subscriptions");
  if (it == j.end() || !it->is_array())
    return Invalid("subscribe: 'subscriptions' is not an array");
  ClientRequest r;
  r.kind = ClientRequest::Kind::kSubscribe;
  for (const nlohmann::json& s : *it) {
    uint32_t id = 0, channel = 0;
    if (!s.is_object() || !s.contains("id") || !s.contains("channelId") || !AsU32(s["id"], id) ||
        !AsU32(s["channelId"], channel))
      return Invalid("subscribe: each subscription needs a u32 'id' and 'channelId'");
    r.subscribe.emplace_back(id, channel);
  }
  return r;
}

ClientRequest ParseUnsubscribe(const nlohmann::json& j) {
  const auto it = j.find("subscriptionIds");
  if (it == j.end() || !it->is_array())
    return Invalid("unsubscribe: 'subscriptionIds' is not an array");
  ClientRequest r;
  r.kind = ClientRequest::Kind::kUnsubscribe;
  for (const nlohmann::json& s : *it) {
    uint32_t id = 0;
    if (!AsU32(s, id)) return Invalid("unsubscribe: subscription ids must be u32 numbers");
    r.unsubscribe.push_back(id);
  }
  return r;
}

}  // namespace

std::string ServerInfoJson(const std::string& name, const std::string& session_id) {
  return nlohmann::json{{"op", "serverInfo"},
                        {"name", name},
                        {"capabilities", {"time"}},
                        {"metadata", nlohmann::json::object()},
                        {"sessionId", session_id}}
      .dump();
}

std::string AdvertiseJson(const std::vector<WsChannel>& channels) {
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const WsChannel& c = channels[i];
    list.push_back({{"id", ChannelId(i)},
                    {"topic", c.topic},
                    {"encoding", c.encoding},
                    {"schemaName", c.schema_name},
                    {"schemaEncoding", c.schema_encoding},
                    {"schema", c.schema}});
  }
  // a schema is text the server made: never invalid UTF-8, but replace rather than throw
  return nlohmann::json{{"op", "advertise"}, {"channels", list}}.dump(
      -1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string StatusJson(StatusLevel level, const std::string& message) {
  return nlohmann::json{{"op", "status"}, {"level", static_cast<int>(level)}, {"message", message}}
      .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string MessageDataFrame(uint32_t subscription_id, uint64_t log_time_ns, const uint8_t* data,
                             std::size_t size) {
  std::string out;
  out.reserve(kMessageDataHeaderBytes + size);
  out.push_back(static_cast<char>(kOpMessageData));
  AppendLe(out, subscription_id, 4);
  AppendLe(out, log_time_ns, 8);
  out.append(reinterpret_cast<const char*>(data), size);
  return out;
}

std::string TimeFrame(uint64_t time_ns) {
  std::string out;
  out.reserve(kTimeFrameBytes);
  out.push_back(static_cast<char>(kOpTime));
  AppendLe(out, time_ns, 8);
  return out;
}

ClientRequest ParseClientText(const std::string& text) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded()) return Invalid("not JSON");
  if (!j.is_object()) return Invalid("not a JSON object");
  const auto op = j.find("op");
  if (op == j.end() || !op->is_string()) return Invalid("no string 'op'");
  const std::string name = op->get<std::string>();
  if (name == "subscribe") return ParseSubscribe(j);
  if (name == "unsubscribe") return ParseUnsubscribe(j);
  // the "time" capability is the only one: no parameters, services, client publishing, ...
  return Invalid("unsupported op '" + name + "'");
}

std::vector<std::string> Subscriptions::Apply(const ClientRequest& request) {
  std::vector<std::string> errors;
  auto by_id = [this](uint32_t id) {
    return std::find_if(entries_.begin(), entries_.end(),
                        [id](const auto& e) { return e.first == id; });
  };
  for (const auto& entry : request.subscribe) {
    const uint32_t id = entry.first, channel_id = entry.second;  // clang 14: no bindings in lambdas
    if (channel_id == 0 || channel_id > channel_count_) {
      errors.push_back("subscribe: unknown channel id " + std::to_string(channel_id));
    } else if (by_id(id) != entries_.end()) {
      errors.push_back("subscribe: subscription id " + std::to_string(id) + " is in use");
    } else if (std::any_of(entries_.begin(), entries_.end(),
                           [&](const auto& e) { return e.second == channel_id - 1; })) {
      errors.push_back("subscribe: channel " + std::to_string(channel_id) +
                       " is already subscribed");
    } else {
      entries_.emplace_back(id, channel_id - 1);
    }
  }
  for (const uint32_t id : request.unsubscribe) {
    const auto it = by_id(id);
    if (it == entries_.end())
      errors.push_back("unsubscribe: unknown subscription id " + std::to_string(id));
    else
      entries_.erase(it);
  }
  std::sort(entries_.begin(), entries_.end());
  return errors;
}

}  // namespace swima::foxglove::protocol
