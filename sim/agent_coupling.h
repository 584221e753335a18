// The agent-world coupling, the one loop the swarm (sim/) and the paper's experiments
// (experiments/) both run: the firmware ticks at def.firmware.t_s between physics
// steps of world::kPhysicsStepS, against the body's yaw rate after the last physics step, and
// the tails' thrust reaching the body is their mean over the ticks of the step. No DDS.
#pragma once

#include <cstdint>

#include "agents/agent.h"
#include "world/pond.h"

namespace swima::coupling {

// What the coupling carries from tick to tick of one agent (mutable, one per agent).
struct CouplingState {
  uint64_t ticks = 0;               // firmware ticks since the last physics step
  double thrust_sum_n[2] = {0, 0};  // the tails' thrust summed over those ticks
};

// Firmware ticks per physics step (at least one).
uint64_t TicksPerPhysicsStep(const AgentDef& def);

// One firmware tick of `agent` with `command` in its mailbox and the gyro seeing
// `yaw_rate_rad_s`. On the step's last tick the body gets the tails' mean thrust over the step
// and this returns true: the caller then steps the pond (every body at once).
bool TickAgent(const AgentDef& def, uint64_t ticks_per_physics, AgentState& agent,
               CouplingState& coupling, const firmware::CommandMailbox& command,
               double yaw_rate_rad_s, world::Pond& pond, world::BodyId body);

// The ticks of one physics step against the body's yaw rate now; `pending` is delivered at
// the first tick and then marked not fresh (a mailbox is read once). Sets the body's mean
// thrust; the caller steps the pond. Safe to run for different bodies in parallel.
void TickThroughPhysicsStep(const AgentDef& def, uint64_t ticks_per_physics, AgentState& agent,
                            CouplingState& coupling, firmware::CommandMailbox& pending,
                            world::Pond& pond, world::BodyId body);

}  // namespace swima::coupling
