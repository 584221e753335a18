// Heading commands for the agents of one pond: ONE reader on the pond's participant takes every
// command and routes it by agent_id into that agent's radio mailbox. A reader per agent would
// make Cyclone store each of the N commands of a step in each of the N agents' readers (N^2
// work; bench/results/scale_profile.md); routing here keeps delivery O(N). The agents keep their
// own participants for what they publish (telemetry, samples).
#pragma once

#include <cstdint>
#include <vector>

#include "agents/firmware/hal.h"
#include "dds/swima_dds.h"

namespace swima::sim {

enum class CommandVerdict : uint8_t {
  kAccepted,      // finite, for an agent of this pond: offered to its mailbox
  kNonFinite,     // NaN or infinite heading: rejected before the firmware
  kUnknownAgent,  // agent_id names no agent of this pond
};

// The pure per-sample decision (no DDS): checks `c` and, when accepted, keeps it in `box` if it
// is newer than what `box` holds (the firmware checks the sequence order itself).
CommandVerdict ClassifyCommand(const dds::HeadingCommand& c, uint32_t agents_in_pond);
void OfferCommand(const dds::HeadingCommand& c, firmware::CommandMailbox& box);

struct AgentCommandCounters {
  uint32_t received = 0;  // samples for this agent
  uint32_t rejected_nonfinite = 0;
  uint32_t newest_seq = 0;  // highest seq received for this agent (0: none yet)
};

class CommandRouter {
 public:
  CommandRouter(const dds::Participant& pond_participant, uint32_t agents_in_pond);

  // Takes everything that arrived and routes it into the per-agent mailboxes.
  void Poll();
  // What arrived for `agent` since the last Collect (box.fresh false: nothing).
  firmware::CommandMailbox Collect(uint32_t agent);
  // Drops what arrived for `agent` (its radio link is down).
  void Discard(uint32_t agent) { boxes_[agent].fresh = false; }

  const AgentCommandCounters& counters(uint32_t agent) const { return counters_[agent]; }
  uint64_t unknown_agent() const { return unknown_agent_; }
  uint64_t nonfinite_total() const;
  bool MatchedWithServer() const { return reader_.MatchedPublications() > 0; }
  // Waits up to `timeout` for more commands.
  void WaitForData(std::chrono::milliseconds timeout) { reader_.WaitForData(timeout); }

 private:
  dds::Reader<dds::HeadingCommand> reader_;
  std::vector<firmware::CommandMailbox> boxes_;
  std::vector<AgentCommandCounters> counters_;
  uint64_t unknown_agent_ = 0;
};

}  // namespace swima::sim
