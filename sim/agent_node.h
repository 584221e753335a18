// An agent's DDS side: its own participant with its telemetry and sample writers. Its heading
// commands arrive through the pond's CommandRouter (one reader for the pond, routed by
// agent_id), which fills the firmware's HAL mailbox; the firmware never sees DDS.
#pragma once

#include <cstdint>
#include <optional>

#include "dds/swima_dds.h"

namespace swima::sim {

class AgentNode {
 public:
  // With `security` (dds::SecurityFilesFor(dir, kAgent, agent_id)) the participant
  // authenticates as this agent and publishes in its own partition (dds::AgentPartition).
  AgentNode(uint32_t domain_id, uint32_t agent_id,
            const std::optional<dds::SecurityFiles>& security = std::nullopt);

  void PublishTelemetry(const dds::AgentTelemetry& t) { telemetry_.Write(t); }
  void PublishSample(const dds::PollutionSample& s) { samples_.Write(s); }

  // True while some reader of this agent's samples is matched (the server, or a user's tool).
  bool SampleReaderMatched() const { return samples_.MatchedSubscriptions() > 0; }
  // True while the mission server's own sample reader is matched (a discovery lookup per
  // matched reader: for after a server crash, not every sample).
  bool ServerSampleReaderMatched() const {
    return samples_.MatchedSubscriptionNamed(dds::qos::kServerSampleReaderName);
  }
  // True once a server's telemetry and sample readers are matched.
  bool MatchedWithServer() const {
    return telemetry_.MatchedSubscriptions() > 0 && samples_.MatchedSubscriptions() > 0;
  }

  uint32_t agent_id() const { return agent_id_; }
  const dds::Participant& participant() const { return participant_; }

 private:
  uint32_t agent_id_;
  dds::Participant participant_;
  dds::Writer<dds::AgentTelemetry> telemetry_;
  dds::Writer<dds::PollutionSample> samples_;
};

}  // namespace swima::sim
