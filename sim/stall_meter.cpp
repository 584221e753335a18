#include "stall_meter.h"

#include <cmath>

namespace swima::sim {

void StepStallMeter(StallMeter& m, double t_s, double x_m, double y_m, bool swimming) {
  if (m.window_start_s < 0) {
    m = {t_s, x_m, y_m, swimming, m.stalled_s};
    return;
  }
  m.swam_throughout = m.swam_throughout && swimming;
  const double length_s = t_s - m.window_start_s;
  if (length_s + 1e-9 < kStallWindowS) return;
  if (m.swam_throughout && std::hypot(x_m - m.x0_m, y_m - m.y0_m) < kStallDistanceM)
    m.stalled_s += length_s;
  m = {t_s, x_m, y_m, swimming, m.stalled_s};
}

}  // namespace swima::sim
