// Frames: the server guides in the pond's frame (tracker), each agent's firmware steers in
// its own boot frame; these turn one into the other from the agent's telemetry.
#pragma once

#include "mission/mission.h"

namespace swima::server {

struct GuidanceState {
  double offset_rad = 0;  // pond frame minus the agent's firmware (boot) frame
  bool have_offset = false;
};

// Updates the firmware-frame offset from a tracker heading and the agent's own estimate.
void UpdateFrameOffset(GuidanceState& g, double tracker_psi_rad, double psi_hat_rad);

// The command the firmware wants: the pond-frame heading in its own frame.
double ToFirmwareFrame(const GuidanceState& g, double pond_heading_rad, double psi_hat_rad);

}  // namespace swima::server
