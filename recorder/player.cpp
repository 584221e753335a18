#include "recorder/player.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>
#include <tuple>

#include "recorder/ros2_schema.h"
#include "recorder/ros2msg_syntax.h"

namespace swima::recorder {
namespace {

std::string At(uint64_t offset) {
  return "offset " + std::to_string(offset) + ": ";
}

double Seconds(mcap::Timestamp t) {
  return static_cast<double>(t) * 1e-9;
}

mcap::Timestamp Nanoseconds(double s) {
  if (!(s > 0)) return 0;
  if (s >= 1.8e10) return std::numeric_limits<mcap::Timestamp>::max();  // past 2^64 ns
  return static_cast<mcap::Timestamp>(std::llround(s * 1e9));
}

}  // namespace

template <dds::TopicType T>
bool Player::Bind(const mcap::Channel& channel) {
  if (channel.topic != RosTopicName(dds::TopicTraits<T>::kTopicName)) return false;
  const uint64_t at = reader_.channel_offset(channel.id);
  const std::string type = RosTypeName(dds::TypeName<T>());
  const auto schema = reader_.schemas().find(channel.schema_id);
  if (schema == reader_.schemas().end())
    throw PlayError(At(at) + "channel " + channel.topic + " has no schema (" + type + " expected)");
  const mcap::Schema& s = schema->second;
  const std::string where = At(reader_.schema_offset(s.id)) + "schema " + s.name + ": ";
  if (s.name != type || s.encoding != "ros2msg")
    throw PlayError(where + "channel " + channel.topic + " needs " + type + " in ros2msg, not " +
                    s.name + " in '" + s.encoding + "'");
  if (const auto error = Ros2MsgSyntaxError(s.data))
    throw PlayError(where + "does not parse: " + *error);
  if (s.data != Ros2MsgSchema(type))
    throw PlayError(where + "is not the definition this build publishes (idl/swarm_msgs/msg/)");
  if (channel.message_encoding != "cdr")
    throw PlayError(At(at) + "channel " + channel.topic + " has message encoding '" +
                    channel.message_encoding + "', not cdr");
  channels_[channel.id] = {channel.topic, writers_.size()};
  writers_.push_back(dds::RawWriter::For<T>(participant_));
  return true;
}

Player::Player(const mcap::Reader& reader, uint32_t domain_id)
    : reader_(reader), participant_(domain_id, "swima-replay") {
  for (const auto& entry : reader.channels()) {
    const mcap::Channel& channel = entry.second;  // clang 14 captures no structured bindings
    const bool bound =
        std::apply([&](auto... sample) { return (Bind<decltype(sample)>(channel) || ...); },
                   dds::AllTopicTypes{});
    if (!bound) skipped_.push_back(channel.topic);
  }
  CheckMessages();
}

void Player::CheckMessages() const {
  for (const mcap::Message& m : reader_.messages()) {
    const auto channel = channels_.find(m.channel_id);
    if (channel == channels_.end()) continue;
    try {
      writers_[channel->second.writer].Check(m.data);
    } catch (const std::invalid_argument& e) {
      throw PlayError(At(m.file_offset) + "message " + std::to_string(m.sequence) + " on " +
                      channel->second.ros_topic + " at log time " + std::to_string(m.log_time) +
                      " ns: " + e.what());
    }
  }
}

uint32_t Player::MatchedReaders() const {
  uint32_t n = 0;
  for (const dds::RawWriter& w : writers_) n += w.MatchedSubscriptions();
  return n;
}

PlayFigures Player::Play(const PlayOptions& o,
                         const std::function<void(const mcap::Message&)>& on_message) {
  using Clock = std::chrono::steady_clock;
  const mcap::Timestamp from = Nanoseconds(o.from_s), to = Nanoseconds(o.to_s);
  std::vector<const mcap::Message*> order;
  for (const mcap::Message& m : reader_.messages())
    if (channels_.count(m.channel_id) && m.log_time >= from && m.log_time <= to)
      order.push_back(&m);
  std::stable_sort(order.begin(), order.end(), [](const mcap::Message* a, const mcap::Message* b) {
    return a->log_time < b->log_time;  // file order among equal log times
  });

  PlayFigures fig;
  const auto wait_until = Clock::now() + std::chrono::duration<double>(o.wait_readers_s);
  while ((fig.readers_matched = MatchedReaders()) < o.wait_readers && Clock::now() < wait_until)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  // a writer sees a reader match before that reader has discovered the writer, and a reader
  // drops data from a writer it does not know yet: give the readers' side time to catch up
  if (o.wait_readers > 0) std::this_thread::sleep_for(kReaderSideDiscovery);
  if (order.empty()) return fig;
  fig.first_s = Seconds(order.front()->log_time);
  const Clock::time_point start = Clock::now();
  for (const mcap::Message* m : order) {
    if (o.realtime > 0) {
      const double offset_s = Seconds(m->log_time - order.front()->log_time) / o.realtime;
      std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(
                                                std::chrono::duration<double>(offset_s)));
    }
    const Channel& channel = channels_.at(m->channel_id);
    writers_[channel.writer].Write(m->data);
    ++fig.sent[channel.ros_topic];
    ++fig.messages;
    fig.last_s = Seconds(m->log_time);
    if (on_message) on_message(*m);
  }
  for (const dds::RawWriter& w : writers_) w.WaitForAcks(std::chrono::seconds(2));
  return fig;
}

}  // namespace swima::recorder
