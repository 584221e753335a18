// Tests of the LSM6DSOX-like gyro model: bias, scale, noise level and saturation.
#include "agents/models/gyro.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace swima::models {
namespace {

using util::Rng;

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

struct Stats {
  double mean, sd;
};

Stats Sample(const GyroParams& p, GyroState& s, double rate_rad_s, int n, Rng& rng) {
  double sum = 0, sum2 = 0;
  for (int i = 0; i < n; ++i) {
    const double c = GyroSample(p, s, rate_rad_s, 1e-3, rng);
    sum += c;
    sum2 += c * c;
  }
  const double mean = sum / n;
  return {mean, std::sqrt(std::max(0.0, sum2 / n - mean * mean))};
}

TEST(Gyro, DefaultsAreTheDatasheetValues) {
  const GyroParams p = MakeDefaultGyroParams();
  EXPECT_DOUBLE_EQ(p.sensitivity_dps_per_lsb, 8.75e-3);
  EXPECT_DOUBLE_EQ(p.full_scale_dps, 250.0);
}

TEST(Gyro, ZeroRateGivesTheBias) {
  GyroParams p;
  p.bias_walk_dps_rt_s = 0.0;  // a fixed bias for an exact expectation
  Rng rng(11);
  GyroState s{0.5};  // 0.5 dps zero-rate level
  const Stats st = Sample(p, s, 0.0, 20000, rng);
  EXPECT_NEAR(st.mean, 0.5 / 8.75e-3, 0.5);  // 57.1 counts
  // white noise: 3.8 mdps/rtHz x sqrt(833 Hz) = 0.1097 dps = 12.5 counts (plus quantisation)
  EXPECT_NEAR(st.sd, 0.1097 / 8.75e-3, 1.0);
}

TEST(Gyro, ZeroRateWithTheBiasWalk) {
  const GyroParams p;  // with the default random walk
  Rng rng(5);
  GyroState s{-0.8};
  const Stats st = Sample(p, s, 0.0, 10000, rng);  // 10 s: walk ~ 0.006 dps = 0.7 counts
  EXPECT_NEAR(st.mean, -0.8 / 8.75e-3, 4.0);       // -91.4 counts
}

TEST(Gyro, TenDegreesPerSecond) {
  GyroParams p;
  p.bias_walk_dps_rt_s = 0.0;
  Rng rng(3);
  GyroState s{0.0};
  const Stats st = Sample(p, s, 10.0 * kRadPerDeg, 20000, rng);
  EXPECT_NEAR(st.mean, 10.0 / 8.75e-3, 0.5);  // 1142.9 counts
  const Stats neg = Sample(p, s, -10.0 * kRadPerDeg, 20000, rng);
  EXPECT_NEAR(neg.mean, -10.0 / 8.75e-3, 0.5);
}

TEST(Gyro, NoiselessSampleIsQuantised) {
  GyroParams p;
  p.bias_walk_dps_rt_s = 0.0;
  p.noise_density_dps_rt_hz = 0.0;
  Rng rng(1);
  GyroState s{0.0};
  EXPECT_EQ(GyroSample(p, s, 10.0 * kRadPerDeg, 1e-3, rng), 1143);  // round(1142.857)
  EXPECT_EQ(GyroSample(p, s, 0.0, 1e-3, rng), 0);
  s.bias_dps = 0.013;  // 1.486 counts
  EXPECT_EQ(GyroSample(p, s, 0.0, 1e-3, rng), 1);
}

TEST(Gyro, SaturatesAtFullScale) {
  GyroParams p;
  p.bias_walk_dps_rt_s = 0.0;
  Rng rng(9);
  GyroState s{0.0};
  const int16_t fs = static_cast<int16_t>(std::round(250.0 / 8.75e-3));  // 28571
  for (int i = 0; i < 1000; ++i) {
    EXPECT_EQ(GyroSample(p, s, 400.0 * kRadPerDeg, 1e-3, rng), fs);
    EXPECT_EQ(GyroSample(p, s, -400.0 * kRadPerDeg, 1e-3, rng), -fs);
    EXPECT_EQ(GyroSample(p, s, 1e6, 1e-3, rng), fs);  // far beyond: no int16 wrap-around
  }
}

TEST(Gyro, BiasIsDrawnPerDeviceAndDeterministic) {
  const GyroParams p;
  Rng a(42), b(42), c(43);
  const GyroState sa = MakeGyroState(p, a);
  const GyroState sb = MakeGyroState(p, b);
  const GyroState sc = MakeGyroState(p, c);
  EXPECT_EQ(sa.bias_dps, sb.bias_dps);
  EXPECT_NE(sa.bias_dps, sc.bias_dps);
  // 1 sigma = 1 dps over many devices
  double sum2 = 0;
  Rng r(7);
  for (int i = 0; i < 4000; ++i) {
    const double b_dps = MakeGyroState(p, r).bias_dps;
    sum2 += b_dps * b_dps;
  }
  EXPECT_NEAR(std::sqrt(sum2 / 4000), 1.0, 0.05);
}

}  // namespace
}  // namespace swima::models
