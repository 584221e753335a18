// Tests of the Swima heading controller (paper Sec. III-A, eq. 1-4, Table I) against values
// computed by hand, and of the firmware around it: boot, PWM timing, command link, failsafe.
#include "agents/firmware/firmware.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace swima::firmware {
namespace {

// Ticks the firmware spends booting: the power-up timer, then the gyro calibration.
uint32_t BootTicks(const FirmwareParams& p) {
  return p.power_up_ticks + p.bias_calibration_ticks;
}

// Boots the firmware with a constant gyro reading and no command.
void Boot(const FirmwareParams& p, FirmwareState& s, int16_t counts = 0) {
  HalInput in;
  in.gyro_z_counts = counts;
  HalOutput out;
  for (uint32_t i = 0; i < BootTicks(p); ++i) FirmwareTick(p, s, in, out);
}

HalInput Command(uint32_t seq, double heading_rad, int16_t counts = 0, bool enable = true) {
  HalInput in;
  in.gyro_z_counts = counts;
  in.command.fresh = true;
  in.command.seq = seq;
  in.command.heading_rad = heading_rad;
  in.command.enable = enable;
  return in;
}

HalInput Gyro(int16_t counts) {
  HalInput in;
  in.gyro_z_counts = counts;
  return in;
}

// ---------------------------------------------------------------------------------------
// Table I

TEST(FirmwareParams, DefaultsAreTableI) {
  const FirmwareParams p = MakeDefaultFirmwareParams();
  EXPECT_DOUBLE_EQ(p.c_e, 0.5);
  EXPECT_DOUBLE_EQ(p.u_max, 0.07);
  EXPECT_DOUBLE_EQ(p.c_p, 0.07 / 0.2618);  // u_max / 15 deg
  EXPECT_NEAR(p.c_p, 0.26738, 1e-5);
  EXPECT_DOUBLE_EQ(p.c_i, 0.05 * p.c_p);
  EXPECT_DOUBLE_EQ(p.c_1, 2.0);
  EXPECT_DOUBLE_EQ(p.c_2, 1.0);
  EXPECT_DOUBLE_EQ(p.t_s, 0.001);
  EXPECT_DOUBLE_EQ(p.f_a_hz, 2.0);
  EXPECT_EQ(p.mode, ControlMode::kClosedLoop);
  // LSM6DSOX at +-250 dps: 8.75 mdps/LSB
  EXPECT_NEAR(p.gyro_sensitivity_rad_s_per_lsb, 8.75e-3 * std::numbers::pi / 180.0, 1e-15);
  EXPECT_EQ(ValidateFirmwareParams(p), nullptr);
}

TEST(FirmwareParams, ValidateNamesTheBadParameter) {
  FirmwareParams p;
  p.c_e = 1.5;
  ASSERT_NE(ValidateFirmwareParams(p), nullptr);
  EXPECT_NE(std::string(ValidateFirmwareParams(p)).find("c_e"), std::string::npos);
  p = FirmwareParams{};
  p.t_s = std::numeric_limits<double>::quiet_NaN();
  ASSERT_NE(ValidateFirmwareParams(p), nullptr);
  EXPECT_NE(std::string(ValidateFirmwareParams(p)).find("t_s"), std::string::npos);
  p = FirmwareParams{};
  p.f_a_hz = 600.0;  // above 1 / (2 T_s)
  ASSERT_NE(ValidateFirmwareParams(p), nullptr);
  EXPECT_NE(std::string(ValidateFirmwareParams(p)).find("f_a_hz"), std::string::npos);
}

// ---------------------------------------------------------------------------------------
// eq. 1: complementary filter

TEST(ComplementaryFilter, HalfWeightAveragesTheTwoRates) {
  // 0.1 + (0.5 * 0.2 + 0.5 * 0.4) * 0.001 = 0.1003
  EXPECT_NEAR(ComplementaryFilterStep(0.1, 0.2, 0.4, 0.5, 0.001), 0.1003, 1e-15);
  EXPECT_NEAR(ComplementaryFilterStep(0.0, -1.0, 1.0, 0.5, 0.001), 0.0, 1e-15);
}

TEST(ComplementaryFilter, OtherWeights) {
  // 0.1 + (0.75 * 0.2 + 0.25 * 0.4) * 0.001 = 0.10025
  EXPECT_NEAR(ComplementaryFilterStep(0.1, 0.2, 0.4, 0.25, 0.001), 0.10025, 1e-15);
  // c_e = 1: current rate only; c_e = 0: previous rate only
  EXPECT_NEAR(ComplementaryFilterStep(0.0, 0.2, 0.4, 1.0, 0.01), 0.004, 1e-15);
  EXPECT_NEAR(ComplementaryFilterStep(0.0, 0.2, 0.4, 0.0, 0.01), 0.002, 1e-15);
}

TEST(ComplementaryFilter, FirmwareIntegratesTheGyroWithEq1) {
  for (double c_e : {0.5, 0.25}) {
    FirmwareParams p;
    p.c_e = c_e;
    FirmwareState s;
    Boot(p, s);  // bias 0
    const int16_t counts = 1000;
    const double r = counts * p.gyro_sensitivity_rad_s_per_lsb;  // 0.1527 rad/s
    HalOutput out;
    // k = 1: the previous rate is 0 -> psi = c_e r T_s; afterwards each tick adds r T_s
    FirmwareTick(p, s, Gyro(counts), out);
    EXPECT_NEAR(s.psi_hat_rad, c_e * r * p.t_s, 1e-15) << "c_e " << c_e;
    EXPECT_NEAR(s.rate_hat_rad_s, r, 1e-15);
    FirmwareTick(p, s, Gyro(counts), out);
    EXPECT_NEAR(s.psi_hat_rad, (c_e + 1.0) * r * p.t_s, 1e-15);
    // a step down to 0: half weight of the old rate remains for one tick
    FirmwareTick(p, s, Gyro(0), out);
    EXPECT_NEAR(s.psi_hat_rad, (c_e + 1.0 + (1.0 - c_e)) * r * p.t_s, 1e-15);
    FirmwareTick(p, s, Gyro(0), out);
    EXPECT_NEAR(s.psi_hat_rad, (c_e + 1.0 + (1.0 - c_e)) * r * p.t_s, 1e-15);
  }
}

// ---------------------------------------------------------------------------------------
// eq. 2: heading error, wrapped to (-pi, pi]

TEST(HeadingError, FirmwareWrapsTheError) {
  FirmwareParams p;
  FirmwareState s;
  Boot(p, s);
  HalOutput out;
  FirmwareTick(p, s, Command(1, 5.0), out);  // psi_hat = 0
  EXPECT_NEAR(s.psi_e_rad, 5.0 - 2.0 * std::numbers::pi,
              1e-12);  // -1.2832: turn right, the short way
  EXPECT_LT(s.u_psi, 0.0);
}

// ---------------------------------------------------------------------------------------
// eq. 3: PI law

TEST(PiLaw, MatchesClosedFormForConstantRateAndCommand) {
  const FirmwareParams p;
  FirmwareState s;
  Boot(p, s);  // bias 0
  const int16_t counts = 200;
  const double r = counts * p.gyro_sensitivity_rad_s_per_lsb;
  const double psi_d = 0.1;
  const double ts = p.t_s;
  HalOutput out;
  for (int k = 1; k <= 400; ++k) {
    FirmwareTick(p, s, k == 1 ? Command(7, psi_d, counts) : Gyro(counts), out);
    // eq. 1 with a constant rate from k = 1 on: psi[k] = (k - 1/2) r T_s, so
    // sum_j e[j] T_s = T_s (k psi_d - r T_s k^2 / 2)
    const double kk = k;
    const double psi_hat = (kk - 0.5) * r * ts;
    const double e = psi_d - psi_hat;
    const double integral = ts * (kk * psi_d - r * ts * kk * kk / 2.0);
    const double u = p.c_p * e + p.c_i * integral;
    if (k <= 3 || k == 50 || k == 400) {
      EXPECT_NEAR(s.psi_hat_rad, psi_hat, 1e-12) << "k " << k;
      EXPECT_NEAR(s.psi_e_rad, e, 1e-12) << "k " << k;
      EXPECT_NEAR(s.error_integral_rad_s, integral, 1e-12) << "k " << k;
      EXPECT_NEAR(s.u_psi, u, 1e-12) << "k " << k;
    }
  }
}

TEST(PiLaw, FirstTickByHand) {
  const FirmwareParams p;
  FirmwareState s;
  Boot(p, s);
  HalOutput out;
  FirmwareTick(p, s, Command(1, 0.1), out);
  // e = 0.1; integral = 0.1 * 0.001; u = 0.267379679 * 0.1 + 0.013368984 * 1e-4
  EXPECT_NEAR(s.psi_e_rad, 0.1, 1e-15);
  EXPECT_NEAR(s.error_integral_rad_s, 1e-4, 1e-15);
  EXPECT_NEAR(s.u_psi, 0.0267393048, 1e-9);
  // latched at this period start through eq. 4: u1 = 2 (0.07 + u), u2 = 0.07 - u
  EXPECT_NEAR(s.u[0], 0.1934786096, 1e-9);
  EXPECT_NEAR(s.u[1], 0.0432606952, 1e-9);
  EXPECT_EQ(s.on_ticks[0], 97u);  // round(0.19348 * 500)
  EXPECT_EQ(s.on_ticks[1], 22u);  // round(0.04326 * 500)
  EXPECT_TRUE(out.tail_on[0]);
  EXPECT_FALSE(out.tail_on[1]);
}

TEST(PiLaw, IntegralIsClampedAgainstWindUp) {
  for (double sign : {1.0, -1.0}) {
    const FirmwareParams p;
    FirmwareState s;
    Boot(p, s);
    HalOutput out;
    const double psi_d = sign * 3.0;
    FirmwareTick(p, s, Command(1, psi_d), out);
    for (int k = 2; k <= 1000; ++k) FirmwareTick(p, s, Gyro(0), out);
    EXPECT_NEAR(s.error_integral_rad_s, sign * 3.0, 1e-9);  // 1000 x 3 x 1 ms, not yet clamped
    for (int k = 1001; k <= 3000; ++k) FirmwareTick(p, s, Gyro(0), out);
    // clamp: c_i |integral| <= u_psi_limit, i.e. |integral| <= 0.07 / 0.0133690 = 5.236 rad s
    const double lim = p.u_psi_limit / p.c_i;
    EXPECT_NEAR(lim, 5.236, 1e-9);
    EXPECT_NEAR(s.error_integral_rad_s, sign * lim, 1e-12);
    EXPECT_NEAR(s.u_psi, p.c_p * psi_d + sign * p.u_psi_limit, 1e-12);
  }
}

// ---------------------------------------------------------------------------------------
// eq. 4: actuator mapping with Table I

TEST(ActuatorMapping, TableIValues) {
  const FirmwareParams p;
  double u[2];
  ActuatorMapping(p, 0.0, u);
  EXPECT_NEAR(u[0], 0.14, 1e-15);  // c_1 u_max
  EXPECT_NEAR(u[1], 0.07, 1e-15);  // c_2 u_max
  ActuatorMapping(p, p.u_max, u);
  EXPECT_NEAR(u[0], 0.28, 1e-15);
  EXPECT_NEAR(u[1], 0.0, 1e-15);
  ActuatorMapping(p, -p.u_max, u);
  EXPECT_NEAR(u[0], 0.0, 1e-15);
  EXPECT_NEAR(u[1], 0.14, 1e-15);
  ActuatorMapping(p, 0.035, u);
  EXPECT_NEAR(u[0], 0.21, 1e-15);
  EXPECT_NEAR(u[1], 0.035, 1e-15);
}

TEST(ActuatorMapping, ClampsBeyondTheLimitAndNeverNegative) {
  const FirmwareParams p;
  double u[2];
  ActuatorMapping(p, 10.0, u);
  EXPECT_NEAR(u[0], 0.28, 1e-15);
  EXPECT_NEAR(u[1], 0.0, 1e-15);
  ActuatorMapping(p, -10.0, u);
  EXPECT_NEAR(u[0], 0.0, 1e-15);
  EXPECT_NEAR(u[1], 0.14, 1e-15);
  // a wider u_psi limit would drive eq. 4 negative: the mapping clamps at 0
  FirmwareParams wide = p;
  wide.u_psi_limit = 0.2;
  ActuatorMapping(wide, 0.2, u);
  EXPECT_NEAR(u[1], 0.0, 1e-15);
  EXPECT_NEAR(u[0], 0.45, 1e-15);  // 2 (0.07 + 0.2) = 0.54, capped at duty_abs_max
  for (double up = -1.0; up <= 1.0; up += 0.001) {
    ActuatorMapping(wide, up, u);
    EXPECT_GE(u[0], 0.0);
    EXPECT_GE(u[1], 0.0);
    EXPECT_LE(u[0], wide.duty_abs_max);
    EXPECT_LE(u[1], wide.duty_abs_max);
  }
}

TEST(ActuatorMapping, DutyAbsMaxCapsEachTail) {
  FirmwareParams p;
  p.duty_abs_max = 0.1;
  double u[2];
  ActuatorMapping(p, 0.0, u);
  EXPECT_NEAR(u[0], 0.1, 1e-15);
  EXPECT_NEAR(u[1], 0.07, 1e-15);
  ActuatorMapping(p, -p.u_max, u);
  EXPECT_NEAR(u[1], 0.1, 1e-15);
}

// ---------------------------------------------------------------------------------------
// PWM timing

TEST(Pwm, PeriodTicks) {
  FirmwareParams p;
  EXPECT_EQ(PwmPeriodTicks(p), 500u);  // 1 / (2 Hz x 1 ms)
  p.f_a_hz = 1.0;
  EXPECT_EQ(PwmPeriodTicks(p), 1000u);
  p.f_a_hz = 3.0;
  EXPECT_EQ(PwmPeriodTicks(p), 333u);
}

TEST(Pwm, OnTicksAtZeroErrorAndAlternation) {
  const FirmwareParams p;
  FirmwareState s;
  Boot(p, s);
  const uint32_t period = PwmPeriodTicks(p);
  const uint32_t half = period / 2;
  HalOutput out;
  const int periods = 20;
  for (int n = 0; n < periods; ++n) {
    uint32_t on[2] = {0, 0};
    for (uint32_t i = 0; i < period; ++i) {
      FirmwareTick(p, s, Gyro(0), out);
      if (i == 0) {
        EXPECT_EQ(s.on_ticks[0], 70u);  // round(0.14 x 500)
        EXPECT_EQ(s.on_ticks[1], 35u);  // round(0.07 x 500)
      }
      EXPECT_FALSE(out.tail_on[0] && out.tail_on[1]) << "period " << n << " tick " << i;
      if (out.tail_on[0]) {
        EXPECT_LT(i, half) << "tail 1 outside the first half";
      }
      if (out.tail_on[1]) {
        EXPECT_GE(i, half) << "tail 2 outside the second half";
      }
      on[0] += out.tail_on[0];
      on[1] += out.tail_on[1];
    }
    EXPECT_EQ(on[0], 70u) << "period " << n;
    EXPECT_EQ(on[1], 35u) << "period " << n;
  }
}

TEST(Pwm, AlternationHoldsWhileTheDutiesChange) {
  // a turning gyro input makes the error and hence the latched duties vary period to period
  const FirmwareParams p;
  FirmwareState s;
  Boot(p, s);
  const uint32_t period = PwmPeriodTicks(p);
  const uint32_t half = period / 2;
  HalOutput out;
  bool first = true;
  double min_u1 = 1, max_u1 = 0;
  for (int n = 0; n < 40; ++n) {
    uint32_t on[2] = {0, 0};
    uint32_t latched[2] = {0, 0};
    for (uint32_t i = 0; i < period; ++i) {
      const double t = (n * period + i) * p.t_s;
      const auto counts = static_cast<int16_t>(std::lround(3000.0 * std::sin(0.4 * t)));
      HalInput in = first ? Command(1, 0.2, counts) : Gyro(counts);
      first = false;
      FirmwareTick(p, s, in, out);
      if (i == 0) {
        latched[0] = s.on_ticks[0];
        latched[1] = s.on_ticks[1];
        EXPECT_EQ(latched[0], static_cast<uint32_t>(std::lround(s.u[0] * period)));
        EXPECT_EQ(latched[1], static_cast<uint32_t>(std::lround(s.u[1] * period)));
        min_u1 = std::min(min_u1, s.u[0]);
        max_u1 = std::max(max_u1, s.u[0]);
      }
      EXPECT_FALSE(out.tail_on[0] && out.tail_on[1]);
      if (out.tail_on[0]) {
        EXPECT_LT(i, half);
      }
      if (out.tail_on[1]) {
        EXPECT_GE(i, half);
      }
      on[0] += out.tail_on[0];
      on[1] += out.tail_on[1];
    }
    EXPECT_EQ(on[0], latched[0]) << "period " << n;
    EXPECT_EQ(on[1], latched[1]) << "period " << n;
  }
  EXPECT_GT(max_u1 - min_u1, 0.05) << "the test input should vary the duty";
}

TEST(Pwm, DutyAbsMaxCapsTheOnTicks) {
  FirmwareParams p;
  p.duty_abs_max = 0.1;
  FirmwareState s;
  Boot(p, s);
  HalOutput out;
  uint32_t on[2] = {0, 0};
  for (uint32_t i = 0; i < PwmPeriodTicks(p); ++i) {
    FirmwareTick(p, s, Gyro(0), out);
    on[0] += out.tail_on[0];
    on[1] += out.tail_on[1];
  }
  EXPECT_EQ(on[0], 50u);  // 0.1 x 500 instead of 70
  EXPECT_EQ(on[1], 35u);
}

TEST(Pwm, OpenLoopOneHertzFivePercent) {
  FirmwareParams p;
  p.mode = ControlMode::kOpenLoop;
  p.f_a_hz = 1.0;
  p.open_loop_duty = 0.05;
  FirmwareState s;
  Boot(p, s);
  HalOutput out;
  for (int n = 0; n < 5; ++n) {
    uint32_t on[2] = {0, 0};
    int first_on[2] = {-1, -1};
    for (int i = 0; i < 1000; ++i) {
      // a large gyro reading must not matter in open loop
      FirmwareTick(p, s, Gyro(5000), out);
      for (int k = 0; k < 2; ++k) {
        if (out.tail_on[k] && first_on[k] < 0) first_on[k] = i;
        on[k] += out.tail_on[k];
      }
      EXPECT_FALSE(out.tail_on[0] && out.tail_on[1]);
    }
    EXPECT_EQ(on[0], 50u);
    EXPECT_EQ(on[1], 50u);
    EXPECT_EQ(first_on[0], 0);
    EXPECT_EQ(first_on[1], 500);
  }
}

// ---------------------------------------------------------------------------------------
// boot and gyro calibration

TEST(Boot, NoTailOutputUntilCalibrated) {
  const FirmwareParams p;
  FirmwareState s;
  HalOutput out;
  const uint32_t boot = BootTicks(p);
  EXPECT_EQ(boot, 564u);
  for (uint32_t i = 1; i <= boot; ++i) {
    // even a command during boot must not drive the tails
    FirmwareTick(p, s, i == 10 ? Command(1, 1.0) : Gyro(0), out);
    EXPECT_FALSE(out.tail_on[0] || out.tail_on[1]) << "tick " << i;
    EXPECT_EQ(s.mode, i < boot ? FirmwareMode::kBooting : FirmwareMode::kRunning) << "tick " << i;
  }
  FirmwareTick(p, s, Gyro(0), out);
  EXPECT_TRUE(out.tail_on[0]) << "tail 1 starts the first PWM period";
  EXPECT_EQ(s.tick, boot + 1);
}

TEST(Boot, CalibrationRemovesAConstantGyroOffset) {
  const FirmwareParams p;
  FirmwareState s;
  const int16_t offset = 300;  // 2.6 dps zero-rate level
  Boot(p, s, offset);
  EXPECT_NEAR(s.gyro_bias_rad_s, offset * p.gyro_sensitivity_rad_s_per_lsb, 1e-12);
  HalOutput out;
  for (int i = 0; i < 5000; ++i) FirmwareTick(p, s, Gyro(offset), out);
  EXPECT_NEAR(s.psi_hat_rad, 0.0, 1e-9);  // uncalibrated it would be 300 x 1.53e-4 x 5 = 0.23
  EXPECT_NEAR(s.rate_hat_rad_s, 0.0, 1e-12);
}

TEST(Boot, CalibrationAveragesANoisyOffset) {
  const FirmwareParams p;
  FirmwareState s;
  HalInput in;
  HalOutput out;
  for (uint32_t i = 0; i < BootTicks(p); ++i) {
    in.gyro_z_counts = (i % 2 == 0) ? 290 : 310;  // mean 300 over an even count
    FirmwareTick(p, s, in, out);
  }
  ASSERT_EQ(s.mode, FirmwareMode::kRunning);
  EXPECT_NEAR(s.gyro_bias_rad_s, 300.0 * p.gyro_sensitivity_rad_s_per_lsb, 1e-12);
}

// ---------------------------------------------------------------------------------------
// command link

TEST(CommandLink, HostileCommandsAreRejectedAndCounted) {
  const FirmwareParams p;
  FirmwareState s;
  Boot(p, s);
  HalOutput out;
  FirmwareTick(p, s, Command(10, 0.3), out);
  ASSERT_EQ(s.counters.commands_accepted, 1u);
  EXPECT_DOUBLE_EQ(s.psi_d_rad, 0.3);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  FirmwareTick(p, s, Command(11, nan), out);
  FirmwareTick(p, s, Command(12, inf), out);
  FirmwareTick(p, s, Command(13, -inf), out);
  FirmwareTick(p, s, Command(14, 1e7), out);  // finite but absurd
  FirmwareTick(p, s, Command(10, 0.5), out);  // repeated sequence number
  FirmwareTick(p, s, Command(9, 0.6), out);   // decreasing sequence number
  EXPECT_EQ(s.counters.commands_rejected, 6u);
  EXPECT_EQ(s.counters.commands_accepted, 1u);
  EXPECT_DOUBLE_EQ(s.psi_d_rad, 0.3);
  EXPECT_TRUE(std::isfinite(s.u_psi));
  EXPECT_TRUE(std::isfinite(s.psi_e_rad));
  // a later valid one is taken
  FirmwareTick(p, s, Command(11, -0.2), out);
  EXPECT_EQ(s.counters.commands_accepted, 2u);
  EXPECT_DOUBLE_EQ(s.psi_d_rad, -0.2);
  // a mailbox that is not fresh is ignored, not counted
  HalInput stale = Command(50, 1.0);
  stale.command.fresh = false;
  FirmwareTick(p, s, stale, out);
  EXPECT_EQ(s.counters.commands_accepted, 2u);
  EXPECT_EQ(s.counters.commands_rejected, 6u);
  EXPECT_DOUBLE_EQ(s.psi_d_rad, -0.2);
}

TEST(CommandLink, DisableStopsTheTails) {
  const FirmwareParams p;
  FirmwareState s;
  Boot(p, s);
  HalOutput out;
  FirmwareTick(p, s, Command(1, 0.0, 0, /*enable=*/false), out);
  uint32_t on = 0;
  for (int i = 0; i < 2000; ++i) {
    FirmwareTick(p, s, Gyro(0), out);
    on += out.tail_on[0] + out.tail_on[1];
  }
  EXPECT_EQ(on, 0u);
  // the enabling tick sits at PWM position 1 (tick 1 of the run was position 0, then 2000
  // ticks): the rest of that period stays off, the next 1498 ticks (positions 2..1499)
  // hold two whole periods
  FirmwareTick(p, s, Command(2, 0.0, 0, /*enable=*/true), out);
  on += out.tail_on[0] + out.tail_on[1];
  for (int i = 0; i < 1498; ++i) {
    FirmwareTick(p, s, Gyro(0), out);
    on += out.tail_on[0] + out.tail_on[1];
  }
  EXPECT_EQ(on, 2u * (70u + 35u));
}

// ---------------------------------------------------------------------------------------
// failsafe

TEST(Failsafe, HoldThenStopThenRecover) {
  FirmwareParams p;
  p.failsafe_hold_s = 0.5;
  p.failsafe_stop_s = 1.0;
  FirmwareState s;
  Boot(p, s);
  HalOutput out;
  FirmwareTick(p, s, Command(1, 0.25), out);  // ticks_since_command = 1 after this tick
  for (int i = 2; i <= 500; ++i) FirmwareTick(p, s, Gyro(0), out);
  EXPECT_EQ(s.mode, FirmwareMode::kRunning);  // 500 ms of silence: not more than hold_s
  FirmwareTick(p, s, Gyro(0), out);
  EXPECT_EQ(s.mode, FirmwareMode::kFailsafeHold);
  // holding: the last heading stays the reference and the tails keep swimming
  uint32_t on = 0;
  for (int i = 502; i <= 1500; ++i) {
    FirmwareTick(p, s, Gyro(0), out);
    on += out.tail_on[0] + out.tail_on[1];
  }
  EXPECT_EQ(s.mode, FirmwareMode::kFailsafeHold);
  EXPECT_DOUBLE_EQ(s.psi_d_rad, 0.25);
  EXPECT_GT(on, 0u);
  FirmwareTick(p, s, Gyro(0), out);
  EXPECT_EQ(s.mode, FirmwareMode::kFailsafeStop);
  // stopped: no output once the current period is over
  for (int i = 0; i < 500; ++i) FirmwareTick(p, s, Gyro(0), out);
  on = 0;
  for (int i = 0; i < 1000; ++i) {
    FirmwareTick(p, s, Gyro(0), out);
    on += out.tail_on[0] + out.tail_on[1];
  }
  EXPECT_EQ(on, 0u);
  // a fresh valid command brings it back
  FirmwareTick(p, s, Command(2, 0.0), out);
  EXPECT_EQ(s.mode, FirmwareMode::kRunning);
  for (int i = 0; i < 1000; ++i) {
    FirmwareTick(p, s, Gyro(0), out);
    on += out.tail_on[0] + out.tail_on[1];
  }
  EXPECT_GT(on, 0u);
}

TEST(Failsafe, DisabledByDefault) {
  const FirmwareParams p;
  FirmwareState s;
  Boot(p, s);
  HalOutput out;
  FirmwareTick(p, s, Command(1, 0.0), out);
  for (int i = 0; i < 20000; ++i) FirmwareTick(p, s, Gyro(0), out);
  EXPECT_EQ(s.mode, FirmwareMode::kRunning);
}

// ---------------------------------------------------------------------------------------
// reset, report, purity

TEST(FirmwareReset, ClearsEverything) {
  const FirmwareParams p;
  FirmwareState s;
  Boot(p, s, 100);
  HalOutput out;
  FirmwareTick(p, s, Command(5, 1.0, 400), out);
  FirmwareTick(p, s, Command(5, std::numeric_limits<double>::quiet_NaN(), 400), out);
  for (int i = 0; i < 300; ++i) FirmwareTick(p, s, Gyro(400), out);
  ASSERT_NE(s.psi_hat_rad, 0.0);
  ASSERT_NE(s.error_integral_rad_s, 0.0);
  ASSERT_GT(s.counters.commands_rejected, 0u);
  FirmwareReset(s);
  EXPECT_EQ(s.mode, FirmwareMode::kBooting);
  EXPECT_EQ(s.tick, 0u);
  EXPECT_EQ(s.bias_sum_counts, 0);
  EXPECT_EQ(s.gyro_bias_rad_s, 0.0);
  EXPECT_EQ(s.psi_hat_rad, 0.0);
  EXPECT_EQ(s.rate_hat_rad_s, 0.0);
  EXPECT_EQ(s.psi_d_rad, 0.0);
  EXPECT_EQ(s.error_integral_rad_s, 0.0);
  EXPECT_EQ(s.u_psi, 0.0);
  EXPECT_FALSE(s.have_command);
  EXPECT_EQ(s.last_seq, 0u);
  EXPECT_EQ(s.pwm_tick, 0u);
  EXPECT_EQ(s.on_ticks[0], 0u);
  EXPECT_EQ(s.counters.commands_accepted, 0u);
  EXPECT_EQ(s.counters.commands_rejected, 0u);
  // and it boots again from scratch: a stale sequence number is welcome after a reset
  Boot(p, s);
  FirmwareTick(p, s, Command(1, 0.4), out);
  EXPECT_EQ(s.counters.commands_accepted, 1u);
  EXPECT_DOUBLE_EQ(s.psi_d_rad, 0.4);
}

TEST(FirmwareReport, ReflectsTheState) {
  const FirmwareParams p;
  FirmwareState s;
  Boot(p, s);
  HalOutput out;
  FirmwareTick(p, s, Command(1, 0.1, 50), out);
  const FirmwareTelemetry t = FirmwareReport(s);
  EXPECT_EQ(t.psi_hat_rad, s.psi_hat_rad);
  EXPECT_EQ(t.rate_hat_rad_s, s.rate_hat_rad_s);
  EXPECT_EQ(t.psi_d_rad, 0.1);
  EXPECT_EQ(t.u1, s.u[0]);
  EXPECT_EQ(t.u2, s.u[1]);
  EXPECT_EQ(t.mode, FirmwareMode::kRunning);
  EXPECT_EQ(t.commands_rejected, 0u);
  FirmwareTick(p, s, Command(1, 0.2, 50), out);  // the same seq again: rejected
  EXPECT_EQ(FirmwareReport(s).commands_rejected, 1u);
}

TEST(FirmwareTick, IsPure) {
  const FirmwareParams p;
  FirmwareState a, b;
  HalOutput oa, ob;
  for (int i = 0; i < 3000; ++i) {
    const auto counts = static_cast<int16_t>((i * 37) % 401 - 200);
    const HalInput in = (i == 700) ? Command(3, 0.7, counts) : Gyro(counts);
    FirmwareTick(p, a, in, oa);
    FirmwareTick(p, b, in, ob);
    ASSERT_EQ(oa.tail_on[0], ob.tail_on[0]);
    ASSERT_EQ(oa.tail_on[1], ob.tail_on[1]);
  }
  EXPECT_EQ(a.psi_hat_rad, b.psi_hat_rad);
  EXPECT_EQ(a.u_psi, b.u_psi);
}

}  // namespace
}  // namespace swima::firmware
