// The pond's handling of one SimControl sample (rt/swarm/sim_control), apart from DDS and the
// run loop so that it can be tested and fuzzed: what the sample asks for, or a rejection.
//
//   "pause" / "resume"  real-time runs only (lockstep time is the server's)
//   "speed"             real-time runs only; value = real-time factor in [1e-3, 1e6]
//   "end"               end the run (survey complete)
//   "kill"              agent_id = an agent of this pond
// Anything else (an unknown or null command, a speed out of range, an agent that does not
// exist, pause/resume/speed under lockstep) is rejected and counted by the caller.
#pragma once

#include <cstddef>
#include <cstdint>

#include "dds/topic_traits.h"
#include "mission/clock_limits.h"

namespace swima::sim {

// The one range of a real-time factor (its reasons are in mission/clock_limits.h): the web UI
// and the mission file take the same.
using mission::kMaxRealtimeFactor;
using mission::kMinRealtimeFactor;

enum class SimControlAction : uint8_t { kRejected, kPause, kResume, kSpeed, kEnd, kKill };

struct SimControlDecision {
  SimControlAction action = SimControlAction::kRejected;
  double realtime_factor = 0.0;  // kSpeed: the new factor
  uint32_t agent_id = 0;         // kKill: the agent to switch off (< agent_count)
};

SimControlDecision DecideSimControl(const dds::SimControl& c, bool lockstep,
                                    std::size_t agent_count);

}  // namespace swima::sim
