// An agent's DDS side: its own participant, its telemetry and sample writers and its command
// reader. It maps DDS <-> the firmware's HAL mailbox; the firmware never sees DDS.
#pragma once

#include <cstdint>

#include "dds/swima_dds.h"
#include "firmware/hal.h"

namespace swima::sim {

struct CommandCounters {
  uint32_t received = 0;  // samples for this agent
  uint32_t rejected_nonfinite = 0;
  uint32_t foreign = 0;        // samples for other agents (seen by this reader, ignored)
  uint32_t unknown_agent = 0;  // samples for an agent id no agent of the pond has
};

class AgentNode {
 public:
  AgentNode(uint32_t domain_id, uint32_t agent_id, uint32_t agents_in_pond);

  // Takes what arrived; the newest finite command for this agent goes into `box`
  // (box.fresh set). Non-finite headings are rejected and counted here, before the firmware.
  // Returns the highest seq seen for this agent (0 if none).
  uint32_t PollCommands(firmware::CommandMailbox& box);

  void PublishTelemetry(const dds::AgentTelemetry& t) { telemetry_.Write(t); }
  void PublishSample(const dds::PollutionSample& s) { samples_.Write(s); }

  // True once a server's telemetry and sample readers and command writer are matched.
  bool MatchedWithServer() const {
    return telemetry_.MatchedSubscriptions() > 0 && samples_.MatchedSubscriptions() > 0 &&
           commands_.MatchedPublications() > 0;
  }

  uint32_t agent_id() const { return agent_id_; }
  const CommandCounters& counters() const { return counters_; }
  const dds::Participant& participant() const { return participant_; }

 private:
  uint32_t agent_id_;
  uint32_t agents_in_pond_;
  dds::Participant participant_;
  dds::Writer<dds::AgentTelemetry> telemetry_;
  dds::Writer<dds::PollutionSample> samples_;
  dds::Reader<dds::HeadingCommand> commands_;
  CommandCounters counters_;
};

}  // namespace swima::sim
