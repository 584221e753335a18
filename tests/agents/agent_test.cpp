// Tests of one Swima (firmware + gyro + power path + tails) stepped at the firmware tick.
#include "agents/agent.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace swima {
namespace {

void RunTicks(const AgentDef& def, AgentState& s, int ticks, double yaw_rate_rad_s = 0.0) {
  AgentTickInput in;
  in.yaw_rate_rad_s = yaw_rate_rad_s;
  AgentTickOutput out;
  for (int i = 0; i < ticks; ++i) AgentTick(def, s, in, out);
}

uint32_t BootTicks(const AgentDef& def) {
  return def.firmware.power_up_ticks + def.firmware.bias_calibration_ticks;
}

TEST(AgentDef, DefaultValidates) {
  const AgentDef def = MakeDefaultAgentDef();
  EXPECT_NO_THROW(ValidateAgentDef(def));
  EXPECT_DOUBLE_EQ(def.cell.capacity_mah, 14.0);
  EXPECT_DOUBLE_EQ(def.firmware.c_p, 0.07 / 0.2618);
  // FinalizeAgentDef ran: tail 1's path carries the sqrt(2) extra resistance
  EXPECT_GT(def.power.tail_extra_ohm[0], 6.0);
  EXPECT_EQ(def.power.tail_extra_ohm[1], 0.0);
}

TEST(AgentDef, ValidateThrowsForBadValues) {
  AgentDef def = MakeDefaultAgentDef();
  def.cell.capacity_mah = -1.0;
  try {
    ValidateAgentDef(def);
    FAIL() << "negative capacity accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("capacity"), std::string::npos) << e.what();
  }
  def = MakeDefaultAgentDef();
  def.cell.capacity_mah = std::nan("");
  EXPECT_THROW(ValidateAgentDef(def), std::invalid_argument);
  def = MakeDefaultAgentDef();
  def.cell.capacity_mah = 0.0;
  EXPECT_THROW(ValidateAgentDef(def), std::invalid_argument);
  def = MakeDefaultAgentDef();
  def.firmware.c_e = -0.1;
  try {
    ValidateAgentDef(def);
    FAIL() << "bad c_e accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("c_e"), std::string::npos) << e.what();
  }
  def = MakeDefaultAgentDef();
  def.sma.length_m = 0.0;
  EXPECT_THROW(ValidateAgentDef(def), std::invalid_argument);
}

TEST(AgentState, SeededPerAgent) {
  const AgentDef def = MakeDefaultAgentDef();
  const AgentState a = MakeAgentState(def, 1, AgentId{0});
  const AgentState b = MakeAgentState(def, 1, AgentId{0});
  const AgentState c = MakeAgentState(def, 1, AgentId{1});
  const AgentState d = MakeAgentState(def, 2, AgentId{0});
  EXPECT_EQ(a.gyro.bias_dps, b.gyro.bias_dps);
  EXPECT_NE(a.gyro.bias_dps, c.gyro.bias_dps);
  EXPECT_NE(a.gyro.bias_dps, d.gyro.bias_dps);
  EXPECT_TRUE(a.power.mcu_powered);
  EXPECT_DOUBLE_EQ(a.sma[0].temperature_c, def.sma.ambient_c);
  EXPECT_EQ(AgentHealthOf(a), AgentHealth::kBooting);
}

TEST(AgentTick, BootsThenSwimsWithAFullCell) {
  const AgentDef def = MakeDefaultAgentDef();
  AgentState s = MakeAgentState(def, 4, AgentId{0});
  AgentTickInput in;
  AgentTickOutput out;
  double thrust_boot = 0;
  for (uint32_t i = 0; i < BootTicks(def); ++i) {
    AgentTick(def, s, in, out);
    thrust_boot += out.thrust_n[0] + out.thrust_n[1];
  }
  EXPECT_EQ(thrust_boot, 0.0);
  EXPECT_EQ(AgentHealthOf(s), AgentHealth::kRunning);
  double thrust[2] = {0, 0};
  for (int i = 0; i < 10000; ++i) {  // 10 s = 20 PWM periods
    AgentTick(def, s, in, out);
    thrust[0] += out.thrust_n[0];
    thrust[1] += out.thrust_n[1];
  }
  EXPECT_GT(thrust[0], 0.0);
  EXPECT_GT(thrust[1], 0.0);
  EXPECT_EQ(s.counters.brownouts, 0u);
  EXPECT_EQ(s.counters.truncated_pulses, 0u);
  EXPECT_GE(s.counters.full_pulses, 38u);  // 2 per period
  EXPECT_LT(s.cell.soc, 1.0);
  EXPECT_NEAR(s.time_s, (BootTicks(def) + 10000) * 1e-3, 1e-9);
  // the wires got hot enough to transform (tail 1 only partly: see
  // EqualStrokeEnvelopeAtZeroError), not hot enough to burn
  EXPECT_GT(s.sma[0].peak_temperature_c, def.sma.a_s_c);
  EXPECT_GT(s.sma[1].peak_temperature_c, def.sma.a_f_c);
  for (int k = 0; k < 2; ++k) {
    EXPECT_LT(s.sma[k].peak_temperature_c, def.sma.burn_c);
    EXPECT_FALSE(s.sma[k].burnt);
  }
}

TEST(AgentTick, EqualWireEnergyPerPeriodAtZeroError) {
  // Table I: c_1 = 2, c_2 = 1 with tail 1's path sqrt(2) x tail 2's give both wires the same
  // energy per period when swimming straight
  const AgentDef def = MakeDefaultAgentDef();
  AgentState s = MakeAgentState(def, 8, AgentId{0});
  RunTicks(def, s, static_cast<int>(BootTicks(def)));
  ASSERT_EQ(AgentHealthOf(s), AgentHealth::kRunning);
  const double r = models::WireResistanceOhm(def.sma);
  double e[2] = {0, 0};
  AgentTickInput in;
  AgentTickOutput out;
  for (int i = 0; i < 5000; ++i) {
    AgentTick(def, s, in, out);
    for (int k = 0; k < 2; ++k)
      e[k] += s.power.wire_current_a[k] * s.power.wire_current_a[k] * r * 1e-3;
  }
  EXPECT_GT(e[0], 0.0);
  EXPECT_NEAR(e[0] / e[1], 1.0, 0.05);
}

// The paper chooses c_1 and c_2 "ensuring that both soft tails visually have the same stroke
// envelope" when swimming straight: with the plant's tail-1 path (DeriveTailPaths) the two
// tails' peak strokes and mean thrusts match at u_psi = 0 and a full cell. (This failed with
// an earlier, too strong wire cooling, h = 2600 W/m^2K, where tail 1 stayed below A_f.)
TEST(AgentTick, EqualStrokeEnvelopeAtZeroError) {
  const AgentDef def = MakeDefaultAgentDef();
  AgentState s = MakeAgentState(def, 4, AgentId{0});
  RunTicks(def, s, static_cast<int>(BootTicks(def)));
  AgentTickInput in;
  AgentTickOutput out;
  double thrust[2] = {0, 0};
  double max_stroke[2] = {0, 0};
  for (int i = 0; i < 10000; ++i) {
    AgentTick(def, s, in, out);
    for (int k = 0; k < 2; ++k) {
      thrust[k] += out.thrust_n[k];
      max_stroke[k] = std::max(max_stroke[k], s.sma[k].stroke_rad);
    }
  }
  EXPECT_NEAR(thrust[0] / thrust[1], 1.0, 0.2);
  EXPECT_NEAR(max_stroke[0] / max_stroke[1], 1.0, 0.2);
  EXPECT_GT(s.sma[0].peak_temperature_c, def.sma.a_f_c);
}

TEST(AgentTick, BrownOutResetsTheFirmwareAndCounts) {
  const AgentDef def = MakeDefaultAgentDef();
  AgentState s = MakeAgentState(def, 2, AgentId{0});
  s.cell.soc = 0.15;  // a tail pulse sags the cell below 3.38 V (power_path_test)
  AgentTickInput in;
  AgentTickOutput out;
  // the electronics alone keep it up: it boots
  for (uint32_t i = 0; i < BootTicks(def); ++i) {
    AgentTick(def, s, in, out);
    ASSERT_EQ(s.counters.brownouts, 0u) << "tick " << i;
  }
  ASSERT_EQ(s.fw.mode, firmware::FirmwareMode::kRunning);
  // the first pulse (tail 1, at the first PWM period start) browns it out
  AgentTick(def, s, in, out);
  EXPECT_EQ(s.counters.brownouts, 1u);
  EXPECT_EQ(s.power.brownouts, 1u);
  EXPECT_EQ(s.fw.mode, firmware::FirmwareMode::kBooting);
  EXPECT_EQ(s.fw.tick, 0u);  // RAM cleared
  EXPECT_EQ(s.fw.gyro_bias_rad_s, 0.0);
  EXPECT_EQ(AgentHealthOf(s), AgentHealth::kBrownedOut);
  EXPECT_STREQ(AgentHealthName(AgentHealthOf(s)), "browned_out");
  EXPECT_EQ(out.thrust_n[0], 0.0);
  // the unloaded cell recovers at once, the firmware boots again and the next pulse resets
  // it again: a boot loop, one brown-out per boot
  AgentTick(def, s, in, out);
  EXPECT_TRUE(s.power.mcu_powered);
  EXPECT_EQ(AgentHealthOf(s), AgentHealth::kBooting);
  RunTicks(def, s, 3 * static_cast<int>(BootTicks(def) + 2));
  EXPECT_EQ(s.counters.brownouts, 4u);
  EXPECT_LT(s.sma[0].peak_temperature_c, def.sma.a_s_c);  // never a full pulse
}

TEST(AgentTick, IdealRegulatorSwimsOnAHalfEmptyCell) {
  AgentDef def = MakeDefaultAgentDef();
  def.power.ideal_regulator = true;
  AgentState s = MakeAgentState(def, 2, AgentId{0});
  s.cell.soc = 0.15;
  RunTicks(def, s, static_cast<int>(BootTicks(def)) + 5000);
  EXPECT_EQ(s.counters.brownouts, 0u);
  EXPECT_EQ(AgentHealthOf(s), AgentHealth::kRunning);
  EXPECT_GT(s.sma[1].peak_temperature_c, def.sma.a_f_c);
}

TEST(AgentTick, OffAgentDoesNothing) {
  const AgentDef def = MakeDefaultAgentDef();
  AgentState s = MakeAgentState(def, 2, AgentId{0});
  s.off = true;
  AgentTickInput in;
  AgentTickOutput out;
  double thrust = 0;
  for (int i = 0; i < 3000; ++i) {
    AgentTick(def, s, in, out);
    thrust += out.thrust_n[0] + out.thrust_n[1];
  }
  EXPECT_EQ(thrust, 0.0);
  EXPECT_EQ(s.fw.tick, 0u);
  EXPECT_EQ(AgentHealthOf(s), AgentHealth::kOff);
}

TEST(AgentTick, GyroFeedsTheHeadingEstimate) {
  // a true yaw rate after boot shows up in the firmware's heading estimate
  const AgentDef def = MakeDefaultAgentDef();
  AgentState s = MakeAgentState(def, 6, AgentId{0});
  RunTicks(def, s, static_cast<int>(BootTicks(def)));
  const double rate = 10.0 * std::numbers::pi / 180.0;
  RunTicks(def, s, 1000, rate);  // 1 s at 10 deg/s
  EXPECT_NEAR(s.fw.psi_hat_rad, rate * 1.0, 0.01);
  // the controller answers a left drift with a right turn: u_psi < 0, tail 2 gets more
  EXPECT_LT(s.fw.u_psi, 0.0);
}

TEST(AgentTick, SameSeedSameRun) {
  const AgentDef def = MakeDefaultAgentDef();
  AgentState a = MakeAgentState(def, 9, AgentId{3});
  AgentState b = MakeAgentState(def, 9, AgentId{3});
  RunTicks(def, a, 3000, 0.05);
  RunTicks(def, b, 3000, 0.05);
  EXPECT_EQ(a.fw.psi_hat_rad, b.fw.psi_hat_rad);
  EXPECT_EQ(a.cell.soc, b.cell.soc);
  EXPECT_EQ(a.sma[0].temperature_c, b.sma[0].temperature_c);
}

}  // namespace
}  // namespace swima
