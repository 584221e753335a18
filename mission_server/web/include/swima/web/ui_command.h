// A control command from the web UI (POST /api/control), for the mission server's loop.
#pragma once

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "mission/clock_limits.h"

namespace swima::web {

// command is one of:
//   "pause"   stop simulated time            (agent_id, value unused: 0)
//   "resume"  let simulated time run again   (agent_id, value unused: 0)
//   "speed"   value = real-time factor in [kMinRealtimeFactor, kMaxRealtimeFactor]
//             (mission/clock_limits.h: the pond and the mission file take the same range)
//   "kill"    agent_id = the agent to stop   (value unused: 0)
struct UiCommand {
  std::string command;
  std::uint32_t agent_id = 0;
  double value = 0.0;
};

// Parses a request body such as {"command": "kill", "agent_id": 3}. Throws
// std::invalid_argument whose message names the problem: not JSON, not an object, a missing
// or mistyped field, an unknown command or field, a value out of range.
UiCommand ParseUiCommand(const std::string& body);

// What ParseUiCommand accepts, for the page (GET /api/limits), so that it checks the same range
// without a copy of its own: {"realtime_factor": {"min": 0.001, "max": 1000000}}.
nlohmann::json UiLimits();

}  // namespace swima::web
