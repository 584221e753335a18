#include "gyro.h"

#include <algorithm>
#include <cmath>

namespace swima::models {

GyroParams MakeDefaultGyroParams() {
  return GyroParams{};
}

GyroState MakeGyroState(const GyroParams& p, util::Rng& rng) {
  return GyroState{p.zero_rate_sigma_dps * rng.Normal()};
}

int16_t GyroSample(const GyroParams& p, GyroState& s, double true_rate_rad_s, double dt_s,
                   util::Rng& rng) {
  constexpr double kDegPerRad = 57.29577951308232;
  // bias random walk, then white noise over the sensor's bandwidth (ODR / 2)
  s.bias_dps += p.bias_walk_dps_rt_s * std::sqrt(dt_s) * rng.Normal();
  const double noise_dps = p.noise_density_dps_rt_hz * std::sqrt(0.5 * p.odr_hz) * rng.Normal();
  double rate_dps = true_rate_rad_s * kDegPerRad + s.bias_dps + noise_dps;
  rate_dps = std::clamp(rate_dps, -p.full_scale_dps, p.full_scale_dps);
  const double counts = std::round(rate_dps / p.sensitivity_dps_per_lsb);
  return static_cast<int16_t>(std::clamp(counts, -32768.0, 32767.0));
}

}  // namespace swima::models
