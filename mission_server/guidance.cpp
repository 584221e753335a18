#include "guidance.h"

#include <cmath>

#include "geom/angle.h"

namespace swima::server {
void UpdateFrameOffset(GuidanceState& g, double tracker_psi, double psi_hat) {
  const double sample = geom::WrapAngle(tracker_psi - psi_hat);
  if (!g.have_offset) {
    g.offset_rad = sample;
    g.have_offset = true;
    return;
  }
  g.offset_rad =
      geom::WrapAngle(g.offset_rad + 0.2 * geom::WrapAngle(sample - g.offset_rad));  // low-pass
}

double ToFirmwareFrame(const GuidanceState& g, double pond_heading, double psi_hat) {
  // the firmware wraps the error itself; keep the command near its own estimate
  const double target = pond_heading - g.offset_rad;
  return psi_hat + geom::WrapAngle(target - psi_hat);
}

}  // namespace swima::server
