#include "guidance.h"

#include <cmath>

namespace swima::server {
namespace {
constexpr double kPi = 3.14159265358979323846;
double Wrap(double a) {
  a = std::remainder(a, 2 * kPi);
  return a <= -kPi ? a + 2 * kPi : a;
}
}  // namespace

void UpdateFrameOffset(GuidanceState& g, double tracker_psi, double psi_hat) {
  const double sample = Wrap(tracker_psi - psi_hat);
  if (!g.have_offset) {
    g.offset_rad = sample;
    g.have_offset = true;
    return;
  }
  g.offset_rad = Wrap(g.offset_rad + 0.2 * Wrap(sample - g.offset_rad));  // low-pass
}

double ToFirmwareFrame(const GuidanceState& g, double pond_heading, double psi_hat) {
  // the firmware wraps the error itself; keep the command near its own estimate
  const double target = pond_heading - g.offset_rad;
  return psi_hat + Wrap(target - psi_hat);
}

}  // namespace swima::server
