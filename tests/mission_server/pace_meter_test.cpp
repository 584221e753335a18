// PaceMeter (mission_server/pace_meter.h): the measured real-time factor the web UI shows.
#include "mission_server/pace_meter.h"

#include <gtest/gtest.h>

namespace swima::server {
namespace {

TEST(PaceMeter, NothingUntilTheSamplesSpanLongEnough) {
  PaceMeter pace(3.0);
  EXPECT_FALSE(pace.Factor());
  pace.Add(10.0, 0.0);
  EXPECT_FALSE(pace.Factor());
  pace.Add(10.2, 0.8);  // 0.2 s of wall time: less than a tenth of the window
  EXPECT_FALSE(pace.Factor());
  pace.Add(10.5, 2.0);
  ASSERT_TRUE(pace.Factor());
  EXPECT_DOUBLE_EQ(*pace.Factor(), 4.0);
}

TEST(PaceMeter, MeasuresOverTheLastWindowOnly) {
  PaceMeter pace(3.0);
  double sim_s = 0;
  for (int k = 0; k <= 100; ++k) {  // 10 s at 1x, a sample every 0.1 s
    pace.Add(0.1 * k, sim_s);
    sim_s += 0.1;
  }
  EXPECT_NEAR(*pace.Factor(), 1.0, 1e-9);
  for (int k = 101; k <= 200; ++k) {  // then 10 s at 4x: the first 10 s are forgotten
    sim_s += 0.4;
    pace.Add(0.1 * k, sim_s);
  }
  EXPECT_NEAR(*pace.Factor(), 4.0, 1e-9);
}

TEST(PaceMeter, PausedPondHasPaceZero) {
  PaceMeter pace(3.0);
  for (int k = 0; k <= 50; ++k) pace.Add(0.1 * k, 7.5);
  EXPECT_DOUBLE_EQ(*pace.Factor(), 0.0);
}

TEST(PaceMeter, TimeGoingBackStartsOver) {
  PaceMeter pace(3.0);
  pace.Add(0.0, 100.0);
  pace.Add(1.0, 120.0);
  pace.Add(2.0, 1.0);  // a new run's clock
  EXPECT_FALSE(pace.Factor());
}

}  // namespace
}  // namespace swima::server
