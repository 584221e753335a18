#include "pollution.h"

#include <cmath>

namespace swima::world {

double Concentration(const PollutionField& f, double x_m, double y_m, double t_s) {
  double c = f.background;
  for (const auto& s : f.sources) {
    if (t_s < s.start_s || t_s > s.stop_s) continue;
    const double dx = x_m - s.x_m, dy = y_m - s.y_m;
    c += s.strength * std::exp(-(dx * dx + dy * dy) / (2.0 * s.spread_m * s.spread_m));
  }
  return c;
}

}  // namespace swima::world
