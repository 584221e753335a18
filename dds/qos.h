// QoS: a value type over dds_qos_t, and the one place where each topic's QoS profile is defined.
// The profiles are documented per topic in idl/TOPICS.md; change both together.
#pragma once

#include <dds/dds.h>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace swima::dds {

// The policies a Qos sets that a ROS 2 QoS profile names (what a recorder writes down as the
// writers' offered QoS). Unset policies read as Cyclone's defaults.
struct QosPolicies {
  bool reliable = true;
  bool keep_all = false;
  int32_t depth = 1;  // keep-last depth
  bool transient_local = false;
  bool manual_by_topic_liveliness = false;
  int64_t liveliness_lease_ns = -1;  // -1: infinite
};

// Owns a dds_qos_t. Copyable and movable; setters chain: Qos().Reliable().KeepLast(4).
class Qos {
 public:
  Qos();
  Qos(const Qos& other);
  Qos(Qos&& other) noexcept;
  Qos& operator=(Qos other) noexcept;
  ~Qos();

  Qos& Reliable(std::chrono::milliseconds max_blocking_time = std::chrono::milliseconds(100));
  Qos& BestEffort();
  Qos& KeepLast(int32_t depth);
  Qos& KeepAll();
  Qos& Volatile();
  // Late-joining readers get the last `replay_depth` samples of each instance the writer
  // still has (kReplayAll: every sample; the writer keeps them all for the topic's lifetime).
  Qos& TransientLocal(int32_t replay_depth = 1);
  static constexpr int32_t kReplayAll = -1;
  // Only XCDR1: what ROS 2 (rmw_cyclonedds) and Fast DDS 2.x read for @final types.
  Qos& Xcdr1Only();
  // The name announced in discovery for a participant, reader or writer.
  Qos& EntityName(std::string_view name);
  // Manual-by-topic liveliness: the writer stays alive only by writing at least once per
  // `lease`; its readers see its instances go to no-writers when it falls silent.
  Qos& ManualLiveliness(std::chrono::milliseconds lease);
  // One partition for a reader or writer (Cyclone applies it to the entity's implicit
  // publisher or subscriber); "*" and "?" make a reader's partition a pattern.
  Qos& Partition(std::string_view name);
  // Replaces the USER_DATA policy's bytes (what rmw_cyclonedds fills with "key=value;" pairs:
  // a participant's enclave, an endpoint's type hash).
  Qos& UserData(std::string_view bytes);
  // What USER_DATA holds; "" when unset.
  std::string UserDataText() const;
  // A name/value property (participant QoS; dds.sec.* configure DDS Security, dds/security.h).
  Qos& Property(std::string_view name, std::string_view value);

  QosPolicies Policies() const;

  // The Cyclone QoS, for dds/ internals; null only after a move.
  const dds_qos_t* get() const noexcept { return qos_; }

 private:
  dds_qos_t* qos_;
};

// Per-topic profiles. Each is used for the topic, its writers and its readers alike, so a
// writer and a reader built from the same profile always match.
namespace qos {

// The per-agent topics are keyless, as ROS 2's messages are (idl/TOPICS.md, "Keys"): one
// history holds the samples of every agent its writer or reader handles. `agents` is that
// count (1 for an agent's own writer); the depth is AgentTopicDepth(agents).
Qos Telemetry(std::size_t agents = 1);       // rt/swarm/agent_telemetry: reliable, keep-last,
                                             // volatile, manual-by-topic liveliness, 2 s lease
Qos TrackerPose(std::size_t agents = 1);     // rt/swarm/tracker_pose: reliable, keep-last, volatile
Qos HeadingCommand(std::size_t agents = 1);  // rt/swarm/heading_command: reliable, keep-last,
                                             // volatile
// kSamplesInFlightPerAgent per agent, at least kMinAgentTopicDepth: in lockstep one sample per
// agent is in flight (the pond waits for the server's ack before the next step), in real time
// the server takes every loop; the floor covers a tool (swarm echo, a replay) that does not know
// the agent count, for up to 512 agents.
inline constexpr int32_t kSamplesInFlightPerAgent = 2;
inline constexpr int32_t kMinAgentTopicDepth = 1024;
int32_t AgentTopicDepth(std::size_t agents);
Qos PollutionSample();  // rt/swarm/pollution_sample: reliable, keep-all, transient-local
                        // replaying the last kSampleReplayDepth samples per agent
inline constexpr int32_t kSampleReplayDepth = 128;  // 12.8 s at the default pond's 10 Hz
// The entity name of the mission server's sample reader: after a server crash an agent holds
// its samples until this reader (not just any tool's) is matched again.
inline constexpr const char* kServerSampleReaderName = "swima-mission-server-samples";
Qos MissionStatus();     // rt/swarm/mission_status: reliable, keep-last 1, transient-local
Qos Frame();             // rt/swarm/frame: reliable, keep-last 1, volatile, 1 s blocking
Qos Clock();             // rt/swarm/clock: reliable, keep-last 8, volatile
Qos StepAck();           // rt/swarm/step_ack: reliable, keep-last 8, volatile
Qos SimControl();        // rt/swarm/sim_control: reliable, keep-last 32, volatile
Qos RosDiscoveryInfo();  // ros_discovery_info: reliable, keep-last 1, transient-local

}  // namespace qos
}  // namespace swima::dds
