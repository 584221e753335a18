#include "agents/models/concentration_sensor.h"

#include <cmath>

namespace swima::models {

double StepConcentrationSensor(const ConcentrationSensorParams& p, ConcentrationSensorState& s,
                               double true_c, double dt_s, util::Rng& rng) {
  if (!s.primed) {
    s.filtered = true_c;
    s.primed = true;
  }
  const double a = p.response_time_s > 0 ? std::exp(-dt_s / p.response_time_s) : 0.0;
  s.filtered = a * s.filtered + (1.0 - a) * true_c;
  return s.filtered + p.noise_std * rng.Normal();
}

}  // namespace swima::models
