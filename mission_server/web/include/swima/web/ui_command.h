// A control command from the web UI (POST /api/control), for the mission server's loop or a
// replay's.
#pragma once

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>

#include "mission/clock_limits.h"

namespace swima::web {

// The simulated time a replay's page can seek in (`swarm replay --serve`): the recording's
// first and last clock, in seconds.
struct ReplaySpan {
  double start_s = 0.0;
  double end_s = 0.0;
};

// command is one of:
//   "pause"   stop simulated time            (agent_id, value unused: 0)
//   "resume"  let simulated time run again   (agent_id, value unused: 0)
//   "speed"   value = real-time factor in [kMinRealtimeFactor, kMaxRealtimeFactor]
//             (mission/clock_limits.h: the pond and the mission file take the same range)
//   "kill"    agent_id = the agent to stop   (value unused: 0); a live run only
//   "seek"    value = the simulated time to show, in [replay.start_s, replay.end_s]; a replay only
struct UiCommand {
  std::string command;
  std::uint32_t agent_id = 0;
  double value = 0.0;
};

// Parses a request body such as {"command": "kill", "agent_id": 3} for a live run (`replay`
// empty) or {"command": "seek", "value": 12.5} for a replay of `replay`. Throws
// std::invalid_argument whose message names the problem: not JSON, not an object, a missing
// or mistyped field, an unknown command or field, a value out of range, a command the run
// does not take (seek live, kill in a replay).
UiCommand ParseUiCommand(const std::string& body,
                         const std::optional<ReplaySpan>& replay = std::nullopt);

// What ParseUiCommand accepts, for the page (GET /api/limits), so that it checks the same range
// without a copy of its own: {"realtime_factor": {"min": 0.001, "max": 1000000}}, and for a
// replay "replay": {"start_s": 0.1, "end_s": 30} (the page then shows its time slider).
nlohmann::json UiLimits(const std::optional<ReplaySpan>& replay = std::nullopt);

}  // namespace swima::web
