#include "agent_node.h"

#include <cmath>
#include <string>

namespace swima::sim {

AgentNode::AgentNode(uint32_t domain_id, uint32_t agent_id, uint32_t agents_in_pond)
    : agent_id_(agent_id),
      agents_in_pond_(agents_in_pond),
      participant_(domain_id, "swima-agent-" + std::to_string(agent_id)),
      telemetry_(participant_),
      samples_(participant_),
      commands_(participant_) {}

uint32_t AgentNode::PollCommands(firmware::CommandMailbox& box) {
  uint32_t newest = 0;
  for (;;) {
    auto batch = commands_.Take(64);
    if (batch.empty()) break;
    for (const auto& s : batch) {
      if (!s.valid()) continue;
      const dds::HeadingCommand& c = s.data();
      if (c.agent_id != agent_id_) {
        ++counters_.foreign;
        if (c.agent_id >= agents_in_pond_) ++counters_.unknown_agent;
        continue;
      }
      ++counters_.received;
      if (!std::isfinite(c.heading_rad)) {
        ++counters_.rejected_nonfinite;
        continue;
      }
      // the firmware checks the sequence order itself; hand it the newest
      if (!box.fresh || c.seq > box.seq) {
        box.fresh = true;
        box.seq = c.seq;
        box.heading_rad = c.heading_rad;
        box.enable = c.enable;
      }
      if (c.seq > newest) newest = c.seq;
    }
  }
  return newest;
}

}  // namespace swima::sim
