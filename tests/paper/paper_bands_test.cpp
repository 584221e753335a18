// The paper's Section III figures, reproduced by one parameter set: means over seeds 1-3
// (battery) and 1-5 (the closed-loop experiments) must fall in the bands of issue #2.
#include <gtest/gtest.h>

#include <string>

#include "experiments/experiment.h"

namespace swima::experiments {
namespace {

double MeanOver(const std::string& name, int seeds, const std::string& key) {
  double sum = 0;
  for (int s = 1; s <= seeds; ++s) {
    ExperimentOptions o;
    o.name = name;
    o.seed = static_cast<uint64_t>(s);
    const auto r = RunExperiment(o);
    sum += r.sim.at(key).get<double>();
  }
  return sum / seeds;
}

TEST(PaperBands, OpenLoopBattery) {
  double speed = 0, power = 0, runtime = 0, resting = 0, left = 0;
  for (int s = 1; s <= 3; ++s) {
    ExperimentOptions o;
    o.name = "open-loop-battery";
    o.seed = static_cast<uint64_t>(s);
    const auto r = RunExperiment(o);
    speed += r.sim["avg_speed_mm_s"].get<double>() / 3;
    power += r.sim["avg_power_mw"].get<double>() / 3;
    runtime += r.sim["runtime_min"].get<double>() / 3;
    resting += r.sim["resting_voltage_at_stop_v"].get<double>() / 3;
    left += r.sim["energy_left_fraction"].get<double>() / 3;
  }
  EXPECT_NEAR(speed, 22.4, 2.24);
  EXPECT_NEAR(power, 87.0, 8.7);
  EXPECT_NEAR(runtime, 18.0, 1.5);
  EXPECT_GE(resting, 3.6);
  EXPECT_LE(resting, 3.8);
  EXPECT_GE(left, 0.3);
  EXPECT_LE(left, 0.6);
}

TEST(PaperBands, HeadingHold) {
  const double rms = MeanOver("heading-hold", 5, "rms_heading_error_deg");
  EXPECT_GE(rms, 4.5);
  EXPECT_LE(rms, 8.5);
}

TEST(PaperBands, TurnLeft) {
  EXPECT_NEAR(MeanOver("turn-left", 5, "turn_rate_deg_s"), 11.3, 0.2 * 11.3);
}

TEST(PaperBands, TurnRight) {
  EXPECT_NEAR(MeanOver("turn-right", 5, "turn_rate_deg_s"), -14.0, 0.2 * 14.0);
}

// The paper's prediction: a 30 mAh cell with circuitry that uses the whole charge runs
// 76 min at 87 mW. The ideal power path holds the drive at a fixed rail down to the cell's
// cut-off; the cut-off trips under a pulse's ~0.4 V sag with 10-15 % of the charge left.
TEST(PaperBands, IdealRegulatorUsesTheWholeCharge) {
  ExperimentOptions o;
  o.name = "open-loop-battery";
  o.ideal_regulator = true;
  o.capacity_mah = 30;
  const auto r = RunExperiment(o);
  EXPECT_EQ(r.sim["brownouts"].get<int>(), 1);  // the final cut-off only, no resets before it
  EXPECT_LT(r.sim["energy_left_fraction"].get<double>(), 0.2);
  EXPECT_GT(r.sim["runtime_min"].get<double>(), 55.0);
}

}  // namespace
}  // namespace swima::experiments
