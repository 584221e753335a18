// The concentration sensor each Swima carries (the agent's model, not the world's): a
// first-order lag on the true concentration at its position plus additive Gaussian noise.
// The paper's robot carries no pollution sensor; these are the mission file's
// `pollution.sensor` settings (missions/pond_survey.yaml), whose defaults they repeat.
#pragma once

#include "util/rng.h"

namespace swima::models {

struct ConcentrationSensorParams {
  double sample_rate_hz = 10.0;  // mission pollution.sensor.sample_rate_hz
  double noise_std = 0.01;       // mission pollution.sensor.noise_std, concentration units
  double response_time_s = 0.5;  // mission pollution.sensor.response_time_s (first-order lag)
};

struct ConcentrationSensorState {
  double filtered = 0;
  bool primed = false;  // the first step starts the lag at the true value
};

// Advances the sensor's lag by dt at the true concentration; returns a noisy reading.
double StepConcentrationSensor(const ConcentrationSensorParams& p, ConcentrationSensorState& s,
                               double true_c, double dt_s, util::Rng& rng);

}  // namespace swima::models
