// Pollution ground truth (only the pond knows it) and the agents' concentration sensor.
#pragma once

#include <vector>

#include "agents/models/rng.h"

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

struct SensorParams {
  double sample_rate_hz = 10.0;
  double noise_std = 0.01;
  double response_time_s = 0.5;  // first-order lag
};

struct SensorState {
  double filtered = 0;
  bool primed = false;
};

// Advances the sensor's lag by dt at the true concentration; returns a noisy reading.
double StepSensor(const SensorParams& p, SensorState& s, double true_c, double dt_s,
                  models::Rng& rng);

}  // namespace swima::world
