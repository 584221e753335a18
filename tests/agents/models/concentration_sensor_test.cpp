// Tests of the agent's concentration sensor: the first reading starts at the truth, the lag
// follows a step with the configured time constant, and the noise has the configured spread.
#include "agents/models/concentration_sensor.h"

#include <gtest/gtest.h>

#include <cmath>

namespace swima::models {
namespace {

TEST(ConcentrationSensor, FirstReadingIsTheTruthWithoutNoise) {
  ConcentrationSensorParams p;
  p.noise_std = 0.0;
  ConcentrationSensorState s;
  util::Rng rng(1);
  EXPECT_DOUBLE_EQ(StepConcentrationSensor(p, s, 0.7, 0.01, rng), 0.7);
  EXPECT_TRUE(s.primed);
}

TEST(ConcentrationSensor, StepResponseReaches63PercentAfterOneTimeConstant) {
  ConcentrationSensorParams p;
  p.noise_std = 0.0;
  p.response_time_s = 0.5;
  ConcentrationSensorState s;
  util::Rng rng(1);
  StepConcentrationSensor(p, s, 0.0, 0.001, rng);  // primed at 0
  double r = 0.0;
  for (int i = 0; i < 500; ++i) r = StepConcentrationSensor(p, s, 1.0, 0.001, rng);  // 0.5 s
  EXPECT_NEAR(r, 1.0 - std::exp(-1.0), 1e-9);
}

TEST(ConcentrationSensor, ZeroResponseTimeFollowsAtOnce) {
  ConcentrationSensorParams p;
  p.noise_std = 0.0;
  p.response_time_s = 0.0;
  ConcentrationSensorState s;
  util::Rng rng(1);
  StepConcentrationSensor(p, s, 0.0, 0.01, rng);
  EXPECT_DOUBLE_EQ(StepConcentrationSensor(p, s, 2.0, 0.01, rng), 2.0);
}

TEST(ConcentrationSensor, NoiseHasTheConfiguredSpread) {
  ConcentrationSensorParams p;
  p.noise_std = 0.05;
  ConcentrationSensorState s;
  util::Rng rng(7);
  const int n = 20000;
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double e = StepConcentrationSensor(p, s, 1.0, 0.01, rng) - 1.0;
    sum += e;
    sum2 += e * e;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.0, 4 * p.noise_std / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum2 / n - mean * mean), p.noise_std, 0.05 * p.noise_std);
}

}  // namespace
}  // namespace swima::models
