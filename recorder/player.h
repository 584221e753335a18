// Player: a recorded run (an MCAP file `swarm run --record` wrote) published on DDS again: each
// channel on its topic, with its type and the QoS profile of the live run, every message as
// the CDR bytes that were on the wire, in log-time order and with the recorded simulated
// timing scaled by a real-time factor, so `swarm echo`, Fast DDS or ROS 2 tools see the run
// again.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "dds/swima_dds.h"
#include "mcap/reader.h"

namespace swima::recorder {

struct PlayOptions {
  double realtime = 1.0;  // simulated seconds per wall second; 0: as fast as possible
  double from_s = 0;      // simulated time window, inclusive
  double to_s = std::numeric_limits<double>::infinity();
  uint32_t wait_readers = 0;   // before the first message: wait for this many matched readers
  double wait_readers_s = 10;  // ... at most this long (then play anyway)
};

struct PlayFigures {
  std::map<std::string, uint64_t> sent;  // by ROS topic name ("/swarm/clock": 101)
  uint64_t messages = 0;
  double first_s = 0, last_s = 0;  // simulated time of the first and last message sent
  uint32_t readers_matched = 0;    // when playing started
};

// A message of the file the player cannot send: what() names the file offset (the channel's
// or schema's record) or the message (topic, sequence, log time) and what is wrong.
class PlayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Checks every channel and schema of `reader` in the constructor (each must be a swarm_msgs
// topic this build knows, encoded "cdr", its ros2msg schema parsing and equal to this build's)
// and every message payload against its type; throws PlayError for the first one that fails,
// before anything is published. Channels of other topics are left out, named in skipped().
class Player {
 public:
  Player(const mcap::Reader& reader, uint32_t domain_id);

  // Publishes the messages with log time in [from_s, to_s]; `on_message` (may be empty) sees
  // each one after it is written.
  PlayFigures Play(const PlayOptions& options,
                   const std::function<void(const mcap::Message&)>& on_message = {});
  // After wait_readers have matched, this long before the first message (see Play).
  static constexpr std::chrono::milliseconds kReaderSideDiscovery{500};
  const std::vector<std::string>& skipped() const noexcept { return skipped_; }

 private:
  struct Channel {
    std::string ros_topic;
    std::size_t writer;  // index in writers_
  };
  template <dds::TopicType T>
  bool Bind(const mcap::Channel& channel);
  void CheckMessages() const;
  uint32_t MatchedReaders() const;

  const mcap::Reader& reader_;
  dds::Participant participant_;
  std::vector<dds::RawWriter> writers_;
  std::map<uint16_t, Channel> channels_;  // by MCAP channel id
  std::vector<std::string> skipped_;
};

}  // namespace swima::recorder
