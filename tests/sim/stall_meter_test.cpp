// StepStallMeter (sim/stall_meter.h): time swimming without headway, in whole windows.
#include "sim/stall_meter.h"

#include <gtest/gtest.h>

namespace swima::sim {
namespace {

constexpr double kDtS = 0.01;  // the pond's physics step

// steps the meter for duration_s from t0_s, moving at speed_m_s along x
double Swim(StallMeter& m, double t0_s, double duration_s, double x0_m, double speed_m_s,
            bool swimming) {
  const int steps = static_cast<int>(duration_s / kDtS + 0.5);
  double x = x0_m;
  for (int k = 0; k <= steps; ++k) {
    x = x0_m + speed_m_s * k * kDtS;
    StepStallMeter(m, t0_s + k * kDtS, x, 0.0, swimming);
  }
  return x;
}

TEST(StallMeter, SwimmingFreelyIsNeverStalled) {
  StallMeter m;
  Swim(m, 0, 60, 0, 0.028, true);
  EXPECT_EQ(m.stalled_s, 0.0);
}

TEST(StallMeter, PinnedWhileSwimmingCountsWholeWindows) {
  StallMeter m;
  Swim(m, 0, 10, 0.5, 0.0, true);  // pressed against a wall: no headway for 10 s
  EXPECT_NEAR(m.stalled_s, 10.0, 1e-9);
}

TEST(StallMeter, StoppedTailsAreNotAStall) {
  StallMeter m;
  Swim(m, 0, 10, 0.5, 0.0, false);  // at the retrieval point, tails off
  EXPECT_EQ(m.stalled_s, 0.0);
}

TEST(StallMeter, SlowCreepBelowTheThresholdIsAStall) {
  StallMeter m;
  // 4 mm/s: 8 mm per 2 s window, under kStallDistanceM
  Swim(m, 0, 8, 0, 0.004, true);
  EXPECT_NEAR(m.stalled_s, 8.0, 1e-9);
  StallMeter free;
  Swim(free, 0, 8, 0, 0.006, true);  // 12 mm per window: headway
  EXPECT_EQ(free.stalled_s, 0.0);
}

TEST(StallMeter, AWindowWithTailsOffPartWayIsNotAStall) {
  StallMeter m;
  const double x = Swim(m, 0, 1.0, 0, 0.0, true);
  Swim(m, 1.0 + kDtS, 1.0, x, 0.0, false);  // the server stops it half-way through the window
  Swim(m, 2.0 + 2 * kDtS, 4.0, x, 0.0, true);
  // windows 0-2 s and 2-4 s each hold a step with the tails off; only 4-6 s counts
  EXPECT_NEAR(m.stalled_s, 2.0, 0.02);
}

}  // namespace
}  // namespace swima::sim
