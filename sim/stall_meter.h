// Time an agent spends stalled: swimming (firmware in control, tails enabled) but making no
// headway, as when pinned against a wall or a rock. Measured on the true body positions, so
// report.json can say how long each agent was stuck whatever the server believed.
//
//   StallMeter m;
//   each physics step: StepStallMeter(m, t_s, x_m, y_m, swimming);
//   m.stalled_s   // whole windows in which it swam throughout and moved < kStallDistanceM
#pragma once

#include "agents/agent.h"

namespace swima::sim {

// A window of four actuation periods (the paper's f_a = 2 Hz), so the tails' pulsing averages
// out; in it a Swima swims ~0.056 m (0.028 m/s, the server's closed-loop speed). Less than a
// fifth of that is no headway; a turn at the 0.12 m turning radius still covers the arc.
inline constexpr double kStallWindowS = 2.0;
inline constexpr double kStallDistanceM = 0.01;

struct StallMeter {
  double window_start_s = -1;  // < 0: no window open
  double x0_m = 0, y0_m = 0;   // where the window started
  bool swam_throughout = true;
  double stalled_s = 0;
};

void StepStallMeter(StallMeter& m, double t_s, double x_m, double y_m, bool swimming);

// Swimming: the firmware in control with its tails enabled (not switched off, not hung).
inline bool Swimming(const AgentState& s) {
  return s.fw.mode == firmware::FirmwareMode::kRunning && s.fw.enabled && !s.off && !s.hung;
}

}  // namespace swima::sim
