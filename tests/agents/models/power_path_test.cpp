// Tests of the power path: cell -> LDO -> electronics and cell -> MOSFET -> SMA wires,
// the brown-out reset and its recovery, the ideal-regulator variant, the tail-path derivation.
#include "agents/models/power_path.h"

#include <gtest/gtest.h>

#include <cmath>

#include "agents/models/sma_tail.h"

namespace swima::models {
namespace {

struct Fixture {
  CellParams cell = MakeDefaultCellParams();
  SmaParams sma = MakeDefaultSmaParams();
  PowerPathParams power;
  double wire_ohm = WireResistanceOhm(sma);  // 14.886 ohm
  Fixture() { DeriveTailPaths(power, wire_ohm, cell); }
  // total resistance from the cell's OCV through tail k's path
  double Loop(int k) const {
    return wire_ohm + power.mosfet_on_ohm + power.tail_extra_ohm[k] + cell.r0_ohm;
  }
};

const bool kNone[2] = {false, false};
const bool kTail1[2] = {true, false};
const bool kTail2[2] = {false, true};
const bool kBoth[2] = {true, true};

TEST(PowerPath, ResetThreshold) {
  const PowerPathParams p;
  EXPECT_NEAR(ResetThresholdV(p), 3.38, 1e-12);  // 3.3 V LDO + 80 mV dropout
}

TEST(PowerPath, TailOnePathIsSqrtTwoTimesTailTwo) {
  const Fixture f;
  EXPECT_EQ(f.power.tail_extra_ohm[1], 0.0);
  // tail 2 loop: 14.886 + 0.25 + 1.5 = 16.636 ohm; tail 1: sqrt(2) x that = 23.527 ohm
  EXPECT_NEAR(f.Loop(1), 16.636, 1e-9);
  EXPECT_NEAR(f.Loop(0), std::sqrt(2.0) * 16.636, 1e-9);
  EXPECT_NEAR(f.power.tail_extra_ohm[0], (std::sqrt(2.0) - 1.0) * 16.636, 1e-9);  // 6.891 ohm
}

TEST(PowerPath, TailOneWirePowerIsHalfOfTailTwo) {
  // so that c_1 = 2, c_2 = 1 (Table I) give both wires the same energy per period
  const Fixture f;
  double p_wire[2];
  for (int k = 0; k < 2; ++k) {
    CellState cell;
    PowerPathState s;
    const PowerStep st =
        StepPowerPath(f.power, f.cell, f.wire_ohm, s, cell, k == 0 ? kTail1 : kTail2, 1e-3);
    ASSERT_FALSE(st.reset_now);
    p_wire[k] = st.wire_current_a[k] * st.wire_current_a[k] * f.wire_ohm;
    EXPECT_EQ(st.wire_current_a[1 - k], 0.0);
  }
  EXPECT_NEAR(p_wire[0] / p_wire[1], 0.5, 1e-9);
  EXPECT_NEAR(0.14 * p_wire[0], 0.07 * p_wire[1], 1e-9);
}

TEST(PowerPath, ElectronicsAloneAtFullCharge) {
  const Fixture f;
  CellState cell;
  PowerPathState s;
  const PowerStep st = StepPowerPath(f.power, f.cell, f.wire_ohm, s, cell, kNone, 1e-3);
  EXPECT_FALSE(st.reset_now);
  EXPECT_TRUE(s.mcu_powered);
  EXPECT_NEAR(s.last_terminal_v, 4.2 - 1.5 * 3.5e-3, 1e-12);
  EXPECT_NEAR(s.last_current_a, 3.5e-3, 1e-15);
  EXPECT_NEAR(cell.charge_used_c, 3.5e-6, 1e-15);
}

TEST(PowerPath, NoResetAtFullChargeForEitherTailOrBoth) {
  const Fixture f;
  // E = 4.2 - 1.5 x 3.5 mA = 4.19475 V; V = E / (1 + R0 G)
  const double e = 4.2 - 1.5 * 3.5e-3;
  const double r2 = f.wire_ohm + 0.25;               // 15.136 ohm
  const double r1 = r2 + f.power.tail_extra_ohm[0];  // 22.027 ohm
  struct Case {
    const bool* gate;
    double v;
  } cases[] = {{kTail2, e / (1 + 1.5 / r2)},                 // 3.8165 V
               {kTail1, e / (1 + 1.5 / r1)},                 // 3.9273 V
               {kBoth, e / (1 + 1.5 * (1 / r1 + 1 / r2))}};  // 3.5939 V
  EXPECT_NEAR(cases[0].v, 3.8165, 1e-4);
  EXPECT_NEAR(cases[2].v, 3.5939, 1e-4);
  for (const Case& c : cases) {
    CellState cell;
    PowerPathState s;
    const PowerStep st = StepPowerPath(f.power, f.cell, f.wire_ohm, s, cell, c.gate, 1e-3);
    EXPECT_FALSE(st.reset_now);
    EXPECT_TRUE(s.mcu_powered);
    EXPECT_NEAR(s.last_terminal_v, c.v, 1e-12);
    EXPECT_GT(s.last_terminal_v, ResetThresholdV(f.power));
    for (int k = 0; k < 2; ++k)
      EXPECT_NEAR(st.wire_current_a[k], c.gate[k] ? c.v / (k == 0 ? r1 : r2) : 0.0, 1e-12);
  }
}

TEST(PowerPath, TailTwoPulseAtHalfChargeDoesNotReset) {
  const Fixture f;
  CellState cell;
  cell.soc = 0.5;  // OCV 3.73 V -> 3.389 V under a tail-2 pulse, just above 3.38 V
  PowerPathState s;
  const PowerStep st = StepPowerPath(f.power, f.cell, f.wire_ohm, s, cell, kTail2, 1e-3);
  EXPECT_FALSE(st.reset_now);
  EXPECT_NEAR(s.last_terminal_v, (3.73 - 1.5 * 3.5e-3) / (1 + 1.5 / 15.136), 1e-9);
}

TEST(PowerPath, BrownOutThenRecovery) {
  const Fixture f;
  CellState cell;
  cell.soc = 0.15;  // OCV 3.59 V
  PowerPathState s;
  // tail 2 pulse: (3.59 - 0.00525) / (1 + 1.5 / 15.136) = 3.2615 V < 3.38 V
  PowerStep st = StepPowerPath(f.power, f.cell, f.wire_ohm, s, cell, kTail2, 1e-3);
  EXPECT_TRUE(st.reset_now);
  EXPECT_FALSE(s.mcu_powered);
  EXPECT_EQ(s.brownouts, 1u);
  EXPECT_EQ(st.wire_current_a[1], 0.0);        // the gate let go with the MCU
  EXPECT_NEAR(s.last_terminal_v, 3.59, 1e-9);  // unloaded
  EXPECT_EQ(s.last_current_a, 0.0);
  // in reset, a requested gate is not driven; the unloaded cell (3.585 V with the
  // electronics) is above 3.38 + 0.05 V, so the MCU comes back on the next step
  st = StepPowerPath(f.power, f.cell, f.wire_ohm, s, cell, kTail2, 1e-3);
  EXPECT_TRUE(st.released_now);
  EXPECT_TRUE(s.mcu_powered);
  EXPECT_EQ(st.wire_current_a[1], 0.0);
  EXPECT_EQ(s.brownouts, 1u);
  // with the load gone it stays up
  for (int i = 0; i < 1000; ++i) {
    st = StepPowerPath(f.power, f.cell, f.wire_ohm, s, cell, kNone, 1e-3);
    EXPECT_FALSE(st.reset_now);
  }
  EXPECT_TRUE(s.mcu_powered);
  // tail 1 alone sags it too: 3.58475 / (1 + 1.5 / 22.027) = 3.3562 V
  st = StepPowerPath(f.power, f.cell, f.wire_ohm, s, cell, kTail1, 1e-3);
  EXPECT_TRUE(st.reset_now);
  EXPECT_EQ(s.brownouts, 2u);
}

TEST(PowerPath, RecoveryWaitsForThePolarisationToRelax) {
  const Fixture f;
  CellState cell;
  cell.soc = 0.15;
  cell.v_rc_v = 0.2;  // just after heavy pulsing
  PowerPathState s;
  PowerStep st = StepPowerPath(f.power, f.cell, f.wire_ohm, s, cell, kTail2, 1e-3);
  ASSERT_TRUE(st.reset_now);
  // release once 3.59 - v_rc - 0.00525 > 3.43, i.e. v_rc < 0.15475 V:
  // t = 20 s x ln(0.2 / 0.15475) = 5.130 s after the reset step began
  double t = 1e-3;
  while (!s.mcu_powered && t < 20.0) {
    st = StepPowerPath(f.power, f.cell, f.wire_ohm, s, cell, kNone, 1e-3);
    t += 1e-3;
  }
  EXPECT_TRUE(s.mcu_powered);
  EXPECT_NEAR(t, 20.0 * std::log(0.2 / 0.15475), 2e-3);
  EXPECT_NEAR(cell.soc, 0.15, 1e-12);  // nothing drawn while in reset
}

TEST(PowerPath, NoGateDriveWhileInReset) {
  const Fixture f;
  CellState cell;
  PowerPathState s;
  s.mcu_powered = false;
  cell.soc = 0.0;  // 3.0 V: below the release threshold, stays in reset
  for (int i = 0; i < 100; ++i) {
    const PowerStep st = StepPowerPath(f.power, f.cell, f.wire_ohm, s, cell, kBoth, 1e-3);
    EXPECT_FALSE(st.released_now);
    EXPECT_EQ(st.wire_current_a[0], 0.0);
    EXPECT_EQ(st.wire_current_a[1], 0.0);
  }
  EXPECT_FALSE(s.mcu_powered);
  EXPECT_EQ(cell.charge_used_c, 0.0);
}

TEST(PowerPath, IdealRegulatorRidesThroughThePulseThatResetsTheLdo) {
  Fixture f;
  f.power.ideal_regulator = true;
  CellState cell;
  cell.soc = 0.15;  // the LDO path resets here (test above)
  PowerPathState s;
  for (int i = 0; i < 2000; ++i) {
    const PowerStep st =
        StepPowerPath(f.power, f.cell, f.wire_ohm, s, cell, i % 2 ? kTail1 : kTail2, 1e-3);
    ASSERT_FALSE(st.reset_now) << "step " << i;
    EXPECT_GT(st.wire_current_a[0] + st.wire_current_a[1], 0.0);
  }
  EXPECT_TRUE(s.mcu_powered);
  EXPECT_EQ(s.brownouts, 0u);
  EXPECT_GE(s.last_terminal_v, f.cell.empty_v);
  EXPECT_LT(cell.soc, 0.15);  // it did draw charge
}

TEST(PowerPath, IdealRegulatorStopsAtTheCutOffForGood) {
  Fixture f;
  f.power.ideal_regulator = true;
  CellState cell;
  cell.soc = 0.004;  // OCV 3.032 V: the first pulse pulls it below 3.0 V
  PowerPathState s;
  bool reset = false;
  for (int i = 0; i < 5000 && !reset; ++i)
    reset = StepPowerPath(f.power, f.cell, f.wire_ohm, s, cell, kTail2, 1e-3).reset_now;
  ASSERT_TRUE(reset);
  EXPECT_FALSE(s.mcu_powered);
  EXPECT_EQ(s.brownouts, 1u);
  // no recovery, even after a long rest
  const double soc = cell.soc;
  for (int i = 0; i < 100000; ++i) {
    const PowerStep st = StepPowerPath(f.power, f.cell, f.wire_ohm, s, cell, kNone, 1e-3);
    ASSERT_FALSE(st.released_now);
  }
  EXPECT_FALSE(s.mcu_powered);
  EXPECT_EQ(cell.soc, soc);
}

}  // namespace
}  // namespace swima::models
