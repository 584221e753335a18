// A live consumer of what the recorder takes (the mission server's Foxglove WebSocket bridge):
// the same CDR samples, in the same order and with the same simulated-time stamps, as the MCAP
// file gets, from the one set of readers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace swima::recorder {

// One recorded topic, as a ROS 2 tool names it.
struct TopicDescription {
  std::string ros_topic;       // "/swarm/agent_telemetry"
  std::string schema_name;     // "swarm_msgs/msg/AgentTelemetry"
  std::string schema_ros2msg;  // Ros2MsgSchema(schema_name)
};

class SampleSink {
 public:
  virtual ~SampleSink() = default;
  // Each Record() call first gives its simulated time (ns since the start), then its samples.
  virtual void OnTime(uint64_t sim_time_ns) = 0;
  // `topic_index` indexes Recorder::Topics(); `cdr` is the encapsulation header + XCDR1 payload.
  virtual void OnSample(std::size_t topic_index, uint64_t sim_time_ns,
                        const std::vector<uint8_t>& cdr) = 0;
};

}  // namespace swima::recorder
