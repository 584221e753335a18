// The server's online estimate of one agent's energy (issue #14 item 4): speed over ground and
// turn rate from its tracker poses, discharge per second and per metre from the state of
// charge its telemetry reports, and from them the time and distance left to its brown-out.
// The mission (capacity, regulator, firmware overrides) gives only the prior; each blend is
// the posterior mean of a prior worth a fixed span of swimming plus what was measured, so the
// prior's weight falls as the evidence accumulates. Pure: plain values in, no DDS, no clock.
#pragma once

#include "mission/mission.h"
#include "util/agent_health.h"

namespace swima::server {

// What the mission says before any agent has swum (constant per run).
struct EnergyPrior {
  double discharge_soc_per_s = 0;  // state of charge used per second of closed-loop swimming
  double brownout_soc = 0;         // state of charge at the first brown-out (or cut-off)
  double speed_m_s = 0;            // speed over ground while swimming
  double weight_s = 0;             // the prior is worth this many seconds of measured swimming
  double relative_std = 0;         // the prior's own relative uncertainty (one sigma)
};

EnergyPrior EnergyPriorOf(const mission::Mission& m);

// One agent's evidence (mutable; trivially copyable for the server's checkpoint).
struct EnergyEstimate {
  bool have_pose = false;
  double pose_t_s = 0;  // the newest pose
  // where the current window of continuous swimming started
  double anchor_t_s = 0, anchor_x_m = 0, anchor_y_m = 0, anchor_psi_rad = 0;
  bool have_soc = false;
  double soc_t_s = 0, soc = 1.0;
  double swim_s = 0;         // seconds of swimming with poses either side
  double distance_m = 0;     // ground covered in them
  double turned_rad = 0;     // |heading change| in them
  double soc_swim_s = 0;     // seconds of swimming with telemetry either side
  double soc_used = 0;       // state of charge used in them
  bool browned_out = false;  // the telemetry showed a brown-out (state or counter)
  double brownout_soc = 0;   // the state of charge it happened at
};

// A tracker pose at t_s; `swimming`: the agent was commanded to swim since the last one.
void EnergyObservePose(EnergyEstimate& e, double t_s, double x_m, double y_m, double psi_rad,
                       bool swimming);
// A telemetry sample at t_s: its state of charge, its health and brown-out counter.
void EnergyObserveTelemetry(EnergyEstimate& e, double t_s, double soc, AgentHealth health,
                            unsigned brownouts, bool swimming);

struct EnergyPrediction {
  double speed_m_s = 0;
  double turn_rate_rad_s = 0;
  double discharge_soc_per_s = 0;
  double discharge_soc_per_m = 0;
  double brownout_soc = 0;
  double time_to_brownout_s = 0;  // of swimming, from the newest state of charge
  double range_m = 0;             // ground it can still cover before the brown-out
  double full_range_m = 0;        // from a full cell to the brown-out, at the same rates
  double relative_std = 0;        // the discharge estimate's relative uncertainty
};

EnergyPrediction EnergyPredict(const EnergyPrior& prior, const EnergyEstimate& e);

}  // namespace swima::server
