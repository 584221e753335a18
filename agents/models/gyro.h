// LSM6DSOX-like z-axis rate gyro: bias, bias random walk, white noise, quantization and
// saturation, sampled at the firmware tick.
#pragma once

#include <cstdint>

#include "util/rng.h"

namespace swima::models {

struct GyroParams {
  double sensitivity_dps_per_lsb = 8.75e-3;  // LSM6DSOX datasheet, FS = +-250 dps
  double full_scale_dps = 250.0;             // LSM6DSOX, chosen full scale
  double noise_density_dps_rt_hz = 3.8e-3;   // LSM6DSOX datasheet, rate noise density (HP mode)
  double odr_hz = 1666.0;                    // output data rate >= the 1 kHz tick (datasheet ODR)
  double zero_rate_sigma_dps = 1.0;          // LSM6DSOX zero-rate level, +-1 dps typ. (1 sigma)
  double bias_walk_dps_rt_s = 0.002;         // bias random walk; MEMS-class estimate (assumed)
};

GyroParams MakeDefaultGyroParams();

struct GyroState {
  double bias_dps = 0;  // drawn once per device (per agent) at construction
};

GyroState MakeGyroState(const GyroParams& p, util::Rng& rng);

// One sample of the OUTZ_G register for a true rate (rad/s) over a sample interval dt.
int16_t GyroSample(const GyroParams& p, GyroState& s, double true_rate_rad_s, double dt_s,
                   util::Rng& rng);

}  // namespace swima::models
