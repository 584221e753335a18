#include "sim_controls.h"

#include <cmath>
#include <string_view>

namespace swima::sim {

SimControlDecision DecideSimControl(const dds::SimControl& c, bool lockstep,
                                    std::size_t agent_count) {
  const std::string_view cmd = c.command != nullptr ? c.command : "";
  SimControlDecision d;
  if (cmd == "pause" && !lockstep) {
    d.action = SimControlAction::kPause;
  } else if (cmd == "resume" && !lockstep) {
    d.action = SimControlAction::kResume;
  } else if (cmd == "speed" && !lockstep && std::isfinite(c.value) &&
             c.value >= kMinRealtimeFactor && c.value <= kMaxRealtimeFactor) {
    d.action = SimControlAction::kSpeed;
    d.realtime_factor = c.value;
  } else if (cmd == "end") {
    d.action = SimControlAction::kEnd;
  } else if (cmd == "kill" && c.agent_id < agent_count) {
    d.action = SimControlAction::kKill;
    d.agent_id = c.agent_id;
  }
  return d;
}

}  // namespace swima::sim
