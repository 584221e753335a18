#include "guidance.h"

#include <cmath>

#include "mission/geometry.h"

namespace swima::server {
namespace {
constexpr double kPi = 3.14159265358979323846;
double Wrap(double a) {
  a = std::remainder(a, 2 * kPi);
  return a <= -kPi ? a + 2 * kPi : a;
}
bool Free(const mission::Mission& m, double x, double y) {
  if (!geom::PointInPolygon({x, y}, m.pond.boundary)) return false;
  for (const auto& ob : m.pond.obstacles)
    if (geom::PointInPolygon({x, y}, ob.polygon)) return false;
  return true;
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

double PatrolHeading(const mission::Mission& m, GuidanceState& g, double x, double y,
                     double lookahead) {
  const double ax = x + lookahead * std::cos(g.heading_rad);
  const double ay = y + lookahead * std::sin(g.heading_rad);
  if (!Free(m, ax, ay)) g.heading_rad = Wrap(g.heading_rad + kPi / 2);
  return g.heading_rad;
}

double ToFirmwareFrame(const GuidanceState& g, double pond_heading, double psi_hat) {
  // the firmware wraps the error itself; keep the command near its own estimate
  const double target = pond_heading - g.offset_rad;
  return psi_hat + Wrap(target - psi_hat);
}

}  // namespace swima::server
