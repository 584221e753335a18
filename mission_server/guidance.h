// Heading guidance for one agent from its tracked pose (placeholder behaviour until the
// survey planner drives it: swim the start heading, turn away from walls and obstacles).
#pragma once

#include "mission/mission.h"

namespace swima::server {

struct GuidanceState {
  double heading_rad = 0;  // desired heading in the pond frame
  double offset_rad = 0;   // pond frame minus the agent's firmware (boot) frame
  bool have_offset = false;
};

// Updates the firmware-frame offset from a tracker heading and the agent's own estimate.
void UpdateFrameOffset(GuidanceState& g, double tracker_psi_rad, double psi_hat_rad);

// Desired pond-frame heading: keep going unless the point `lookahead_m` ahead leaves the pond
// or enters an obstacle; then turn left by 90 degrees.
double PatrolHeading(const mission::Mission& m, GuidanceState& g, double x_m, double y_m,
                     double lookahead_m);

// The command the firmware wants: the pond-frame heading in its own frame.
double ToFirmwareFrame(const GuidanceState& g, double pond_heading_rad, double psi_hat_rad);

}  // namespace swima::server
