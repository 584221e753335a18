// Recorder: every DDS topic of a run into one MCAP file with the `ros2` profile, the way
// rosbag2 records ROS 2 topics: one channel per topic ("/swarm/agent_telemetry", encoding
// "cdr", the writers' QoS as `offered_qos_profiles`), one schema per type
// ("swarm_msgs/msg/AgentTelemetry", ros2msg from idl/swarm_msgs/msg/), and each message the
// serialized bytes Cyclone received or sent (CDR encapsulation header + XCDR1), stamped with the
// simulated time (nanoseconds since the start) of the step it was taken in. The same samples go
// to every SampleSink added (the live Foxglove server), with or without a file.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dds/swima_dds.h"
#include "mcap/writer.h"
#include "recorder/sample_sink.h"

namespace swima::recorder {

// Who publishes a topic: the pond's topics of a lockstep step are complete when the server has
// ingested the step; the server's own, once it has sent its decisions.
enum class Side { kPond, kServer };

struct RecorderOptions {
  std::string path;     // the .mcap file; empty: none (the samples go to the sinks only)
  bool frames = false;  // also rt/swarm/frame (large)
  // MCAP Metadata records written first, by name (the server's "swarm_mission": the mission
  // the run was, for `swarm replay`)
  std::map<std::string, std::map<std::string, std::string>> metadata;
  // DDS Security (dds/security.h): the recorder's participant authenticates with these files
  // (in the mission server's process, the server's: Cyclone applies one grant per process)
  // and reads the per-agent topics in the agents' partitions. None: an open participant.
  std::optional<dds::SecurityFiles> security;
};

// Creates its own participant ("swima-recorder") on `domain_id` with one keep-all reader per
// topic: in a process that already receives the topics (the mission server), Cyclone hands
// each arriving sample to every local reader, so recording adds no network traffic, and the
// process's own writes reach it by local delivery. Its own participant, because a participant
// holds one QoS per topic and the recorder's readers keep all while the server's keep last.
// Not copyable or movable; throws std::runtime_error if the file cannot be written.
class Recorder {
 public:
  Recorder(uint32_t domain_id, const RecorderOptions& options);
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // At least `count` messages on `dds_topic` ("rt/swarm/clock") in all, counting earlier calls.
  struct AtLeast {
    const char* dds_topic;
    uint64_t count;
  };
  // Writes everything that has arrived on `side`'s topics, with log time `sim_time_s`. With
  // `at_least` (what the caller's own readers have taken so far: another participant's reader
  // may hold a sample a moment before this one does) it first waits, up to kCatchUpS, for those
  // counts, so each lockstep step's samples carry that step's time.
  void Record(Side side, double sim_time_s, std::initializer_list<AtLeast> at_least = {});
  static constexpr double kCatchUpS = 2.0;
  // True when each pond topic's reader is matched with its writers: `agents` per-agent writers
  // for telemetry and samples, at least one for the others.
  bool Matched(uint32_t agents) const;
  // Records what is left on both sides at `sim_time_s` and closes the file; idempotent.
  void Close(double sim_time_s);

  // Messages recorded so far, by ROS topic name ("/swarm/clock": 3651, ...).
  std::map<std::string, uint64_t> Counts() const;
  const std::string& path() const noexcept { return path_; }

  // The topics, in the order SampleSink::OnSample indexes them.
  const std::vector<TopicDescription>& Topics() const noexcept { return descriptions_; }
  // Every later Record() also goes to `sink` (not owned; it must outlive the recorder's use).
  void AddSink(SampleSink* sink) { sinks_.push_back(sink); }

 private:
  struct Topic {
    dds::RawReader reader;
    uint16_t channel_id;
    Side side;
    bool one_writer_per_agent;
    std::string ros_topic;
    uint32_t sequence = 0;
  };
  template <dds::TopicType T>
  void Add(Side side, bool one_writer_per_agent);

  std::string path_;
  dds::Participant participant_;
  bool secure_;                           // the agents' topics are read in their partitions
  std::unique_ptr<mcap::Writer> writer_;  // null: no file
  std::vector<Topic> topics_;
  std::vector<TopicDescription> descriptions_;
  std::vector<SampleSink*> sinks_;
  void TakeAll(std::size_t topic_index, mcap::Timestamp t);

  std::vector<dds::RawSample> taken_;
  bool closed_ = false;
  bool catch_up_failed_ = false;  // a wait ran out once: the stamps are the arrival step's
};

}  // namespace swima::recorder
