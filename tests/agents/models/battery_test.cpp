// Tests of the Li-ion cell model: OCV curve, sag under load, coulomb counting, RC relaxation
// and the stored energy.
#include "agents/models/battery.h"

#include <gtest/gtest.h>

#include <cmath>

namespace swima::models {
namespace {

TEST(CellOcv, EndsAndKnots) {
  const CellParams p = MakeDefaultCellParams();
  EXPECT_DOUBLE_EQ(CellOcv(p, 1.0), 4.2);
  EXPECT_DOUBLE_EQ(CellOcv(p, 0.0), 3.0);
  EXPECT_NEAR(CellOcv(p, 0.05), 3.40, 1e-12);
  EXPECT_NEAR(CellOcv(p, 0.5), 3.73, 1e-12);
  // linear between knots: halfway between 0.1 (3.55) and 0.2 (3.63)
  EXPECT_NEAR(CellOcv(p, 0.15), 3.59, 1e-12);
  // clamped outside [0, 1]
  EXPECT_DOUBLE_EQ(CellOcv(p, 1.5), 4.2);
  EXPECT_DOUBLE_EQ(CellOcv(p, -0.5), 3.0);
}

TEST(CellOcv, Monotone) {
  const CellParams p;
  double prev = CellOcv(p, 0.0);
  for (int i = 1; i <= 1000; ++i) {
    const double v = CellOcv(p, i / 1000.0);
    EXPECT_GT(v, prev) << "soc " << i / 1000.0;
    prev = v;
  }
}

TEST(CellTerminalVoltage, SagUnderAResistiveLoad) {
  const CellParams p;  // R0 = 1.5 ohm
  CellState s;         // full, RC pair at rest
  // no load: OCV
  EXPECT_DOUBLE_EQ(CellTerminalVoltage(p, s, 0.0, 0.0), 4.2);
  // 15 ohm load: divider 4.2 x 15 / (15 + 1.5) = 3.81818
  EXPECT_NEAR(CellTerminalVoltage(p, s, 0.0, 1.0 / 15.0), 3.8181818181818, 1e-12);
  // a constant 10 mA base current: 4.2 - 1.5 x 0.01 = 4.185
  EXPECT_NEAR(CellTerminalVoltage(p, s, 0.01, 0.0), 4.185, 1e-12);
  // both: (4.2 - 0.015) / (1 + 0.1) = 3.80455
  EXPECT_NEAR(CellTerminalVoltage(p, s, 0.01, 1.0 / 15.0), 4.185 / 1.1, 1e-12);
  // the RC pair's voltage subtracts as well
  s.v_rc_v = 0.1;
  EXPECT_NEAR(CellTerminalVoltage(p, s, 0.0, 1.0 / 15.0), 4.1 / 1.1, 1e-12);
  // at half charge (3.73 V) with 15 ohm: 3.73 / 1.1
  CellState half;
  half.soc = 0.5;
  EXPECT_NEAR(CellTerminalVoltage(p, half, 0.0, 1.0 / 15.0), 3.73 / 1.1, 1e-12);
}

TEST(StepCell, CoulombCounting) {
  const CellParams p;  // 14 mAh = 50.4 C
  CellState s;
  // 1 mA for 3600 s = 1 mAh = 3.6 C: soc drops by 1/14
  for (int i = 0; i < 3600; ++i) StepCell(p, s, 1e-3, 4.0, 1.0);
  EXPECT_NEAR(s.soc, 1.0 - 1.0 / 14.0, 1e-9);
  EXPECT_NEAR(s.charge_used_c, 3.6, 1e-9);
  EXPECT_NEAR(s.energy_out_j, 3.6 * 4.0, 1e-9);  // at a 4 V terminal
}

TEST(StepCell, CapacityScalesTheDrop) {
  CellParams p;
  p.capacity_mah = 28.0;
  CellState s;
  for (int i = 0; i < 3600; ++i) StepCell(p, s, 1e-3, 4.0, 1.0);
  EXPECT_NEAR(s.soc, 1.0 - 1.0 / 28.0, 1e-9);
}

TEST(StepCell, SocNeverBelowZero) {
  const CellParams p;
  CellState s;
  s.soc = 0.01;
  StepCell(p, s, 1.0, 3.0, 10.0);  // 10 C, far more than is left
  EXPECT_EQ(s.soc, 0.0);
  EXPECT_NEAR(s.charge_used_c, 10.0, 1e-12);
}

TEST(StepCell, RcPairChargesAndRelaxes) {
  const CellParams p;  // R1 = 0.3 ohm, tau = 20 s
  CellState s;
  const double i_load = 0.1;
  // 100 ms steps: the exact discretisation makes the step size irrelevant
  for (int i = 0; i < 1000; ++i) StepCell(p, s, i_load, 3.8, 0.1);  // 100 s = 5 tau
  const double v_loaded = i_load * p.r1_ohm * (1.0 - std::exp(-5.0));
  EXPECT_NEAR(s.v_rc_v, v_loaded, 1e-9);
  const double v_term_loaded_rest = CellTerminalVoltage(p, s, 0.0, 0.0);
  for (int i = 0; i < 600; ++i) StepCell(p, s, 0.0, 0.0, 0.1);  // 60 s = 3 tau
  EXPECT_NEAR(s.v_rc_v, v_loaded * std::exp(-3.0), 1e-9);
  // the resting voltage recovers towards the OCV
  const double v_term_relaxed = CellTerminalVoltage(p, s, 0.0, 0.0);
  EXPECT_GT(v_term_relaxed, v_term_loaded_rest + 0.02);
  EXPECT_NEAR(v_term_relaxed, CellOcv(p, s.soc), 0.002);
}

TEST(CellEnergyJ, WholeCellIsCapacityTimesMeanOcv) {
  const CellParams p;
  // charge-weighted mean of the piecewise-linear curve, by hand (trapezoids):
  // 0.05 (3.2 + 3.475) + 0.1 (3.59 + 3.65 + 3.685 + 3.715 + 3.755 + 3.81 + 3.88 + 3.975 +
  // 4.115) = 0.33375 + 3.4175 = 3.75125 V; x 50.4 C = 189.063 J
  EXPECT_NEAR(CellEnergyJ(p, 0.0, 1.0), 50.4 * 3.75125, 1e-6);
  // halves add up; the upper half holds more (higher voltage)
  const double lower = CellEnergyJ(p, 0.0, 0.5);
  const double upper = CellEnergyJ(p, 0.5, 1.0);
  EXPECT_NEAR(lower + upper, CellEnergyJ(p, 0.0, 1.0), 1e-6);
  EXPECT_GT(upper, lower);
  EXPECT_NEAR(CellEnergyJ(p, 0.3, 0.3), 0.0, 1e-12);
}

}  // namespace
}  // namespace swima::models
