// Pollution ground truth (only the pond knows it). The agents' sensor is
// agents/models/concentration_sensor.h.
#pragma once

#include <vector>

namespace swima::world {

struct PlumeSource {
  double x_m, y_m;
  double strength;  // peak concentration at the source
  double spread_m;  // Gaussian standard deviation
  double start_s, stop_s;
};

struct PollutionField {
  std::vector<PlumeSource> sources;
  double background = 0;
};

// Steady Gaussian plumes: background + sum of strength exp(-r^2 / (2 spread^2)) for sources
// active at t.
double Concentration(const PollutionField& f, double x_m, double y_m, double t_s);

}  // namespace swima::world
