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

double StepSensor(const SensorParams& p, SensorState& s, double true_c, double dt_s,
                  models::Rng& rng) {
  if (!s.primed) {
    s.filtered = true_c;
    s.primed = true;
  }
  const double a = p.response_time_s > 0 ? std::exp(-dt_s / p.response_time_s) : 0.0;
  s.filtered = a * s.filtered + (1.0 - a) * true_c;
  return s.filtered + p.noise_std * rng.Normal();
}

}  // namespace swima::world
