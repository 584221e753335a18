#include "agent_coupling.h"

#include <algorithm>
#include <cmath>

namespace swima::coupling {

uint64_t TicksPerPhysicsStep(const AgentDef& def) {
  return static_cast<uint64_t>(
      std::max(1LL, std::llround(world::kPhysicsStepS / def.firmware.t_s)));
}

bool TickAgent(const AgentDef& def, uint64_t ticks_per_physics, AgentState& agent,
               CouplingState& coupling, const firmware::CommandMailbox& command,
               double yaw_rate_rad_s, world::Pond& pond, world::BodyId body) {
  AgentTickInput in;
  in.yaw_rate_rad_s = yaw_rate_rad_s;
  in.command = command;
  AgentTickOutput out;
  AgentTick(def, agent, in, out);
  coupling.thrust_sum_n[0] += out.thrust_n[0];
  coupling.thrust_sum_n[1] += out.thrust_n[1];
  if (++coupling.ticks < ticks_per_physics) return false;
  const double n = static_cast<double>(ticks_per_physics);
  pond.SetThrust(body, coupling.thrust_sum_n[0] / n, coupling.thrust_sum_n[1] / n);
  coupling = CouplingState{};
  return true;
}

void TickThroughPhysicsStep(const AgentDef& def, uint64_t ticks_per_physics, AgentState& agent,
                            CouplingState& coupling, firmware::CommandMailbox& pending,
                            world::Pond& pond, world::BodyId body) {
  const double yaw_rate_rad_s = pond.State(body).yaw_rate_rad_s;
  for (bool stepped = false; !stepped;) {
    const firmware::CommandMailbox command = pending;
    pending.fresh = false;
    stepped =
        TickAgent(def, ticks_per_physics, agent, coupling, command, yaw_rate_rad_s, pond, body);
  }
}

}  // namespace swima::coupling
