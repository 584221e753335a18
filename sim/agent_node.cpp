#include "agent_node.h"

#include <string>

namespace swima::sim {

namespace {

// Under DDS Security an agent may publish only in its own partition (its grant names it).
dds::Qos AgentQos(dds::Qos qos, uint32_t agent_id, bool secure) {
  if (secure) qos.Partition(dds::AgentPartition(agent_id));
  return qos;
}

}  // namespace

AgentNode::AgentNode(uint32_t domain_id, uint32_t agent_id,
                     const std::optional<dds::SecurityFiles>& security)
    : agent_id_(agent_id),
      participant_(domain_id, "swima-agent-" + std::to_string(agent_id), security),
      telemetry_(participant_, AgentQos(dds::qos::Telemetry(), agent_id, security.has_value())),
      samples_(participant_,
               AgentQos(dds::qos::PollutionSample(), agent_id, security.has_value())) {}

}  // namespace swima::sim
