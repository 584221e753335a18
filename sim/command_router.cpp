#include "command_router.h"

#include <cmath>

namespace swima::sim {

CommandVerdict ClassifyCommand(const dds::HeadingCommand& c, uint32_t agents_in_pond) {
  if (c.agent_id >= agents_in_pond) return CommandVerdict::kUnknownAgent;
  if (!std::isfinite(c.heading_rad)) return CommandVerdict::kNonFinite;
  return CommandVerdict::kAccepted;
}

void OfferCommand(const dds::HeadingCommand& c, firmware::CommandMailbox& box) {
  if (box.fresh && c.seq <= box.seq) return;
  box.fresh = true;
  box.seq = c.seq;
  box.heading_rad = c.heading_rad;
  box.enable = c.enable;
}

// Keep-all: the topic is keyless, so a keep-last history would let one writer's flood (a
// hostile or broken tool, tests/interop/hostile_commands.sh) push the server's commands out
// before Poll() takes them; a reader never makes a writer wait, and Poll() runs every step.
CommandRouter::CommandRouter(const dds::Participant& pond_participant, uint32_t agents_in_pond)
    : reader_(pond_participant, dds::qos::HeadingCommand(agents_in_pond).KeepAll()),
      boxes_(agents_in_pond),
      counters_(agents_in_pond) {}

void CommandRouter::Poll() {
  const auto n = static_cast<uint32_t>(boxes_.size());
  for (;;) {
    auto batch = reader_.Take(256);
    if (batch.empty()) break;
    for (const auto& s : batch) {
      if (!s.valid()) continue;
      const dds::HeadingCommand& c = s.data();
      switch (ClassifyCommand(c, n)) {
        case CommandVerdict::kUnknownAgent:
          ++unknown_agent_;
          break;
        case CommandVerdict::kNonFinite:
          ++counters_[c.agent_id].received;
          ++counters_[c.agent_id].rejected_nonfinite;
          break;
        case CommandVerdict::kAccepted: {
          AgentCommandCounters& k = counters_[c.agent_id];
          ++k.received;
          if (c.seq > k.newest_seq) k.newest_seq = c.seq;
          OfferCommand(c, boxes_[c.agent_id]);
          break;
        }
      }
    }
  }
}

firmware::CommandMailbox CommandRouter::Collect(uint32_t agent) {
  firmware::CommandMailbox box = boxes_[agent];
  boxes_[agent].fresh = false;
  return box;
}

uint64_t CommandRouter::nonfinite_total() const {
  uint64_t k = 0;
  for (const auto& c : counters_) k += c.rejected_nonfinite;
  return k;
}

}  // namespace swima::sim
