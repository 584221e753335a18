// Tests of the SMA actuator and tail: Joule heating and cooling, the martensite/austenite
// transformation with hysteresis, and the thrust of the stroke.
#include "agents/models/sma_tail.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace swima::models {
namespace {

TEST(SmaWire, DerivedQuantitiesByHand) {
  const SmaParams p = MakeDefaultSmaParams();
  EXPECT_NEAR(WireResistanceOhm(p), 827.0 * 0.018, 1e-12);         // 14.886 ohm
  const double area = std::numbers::pi / 4.0 * 38.1e-6 * 38.1e-6;  // 1.1401e-9 m^2
  const double mass = 6450.0 * area * 0.018;                       // 1.324e-7 kg
  EXPECT_NEAR(WireHeatCapacityJk(p), mass * 837.0, 1e-15);         // 1.108e-4 J/K
  EXPECT_NEAR(WireHeatCapacityJk(p), 1.1079e-4, 1e-8);
  EXPECT_NEAR(WireLatentHeatJ(p), mass * 24.2e3, 1e-12);
  EXPECT_NEAR(WireCoolingWk(p), 1500.0 * std::numbers::pi * 38.1e-6 * 0.018, 1e-15);  // 3.23e-3 W/K
  EXPECT_NEAR(WireCoolingWk(p), 3.2318e-3, 1e-7);
}

TEST(SmaTail, NoThrustWithoutCurrent) {
  const SmaParams p;
  SmaState s = MakeSmaState(p);
  for (int i = 0; i < 2000; ++i) EXPECT_EQ(StepSmaTail(p, s, 0.0, 1e-3), 0.0);
  EXPECT_DOUBLE_EQ(s.temperature_c, p.ambient_c);
  EXPECT_EQ(s.austenite, 0.0);
  EXPECT_EQ(s.stroke_rad, 0.0);
}

TEST(SmaTail, SteadyStateTemperatureBalancesJouleHeatAndCooling) {
  const SmaParams p;
  const double g = WireCoolingWk(p);
  const double r = WireResistanceOhm(p);
  // 0.1 A: 0.149 W / 3.23 mW/K = 46.1 K above ambient; below A_s: no transformation
  {
    SmaState s = MakeSmaState(p);
    for (int i = 0; i < 1000; ++i) StepSmaTail(p, s, 0.1, 1e-3);  // 1 s = 29 time constants
    EXPECT_NEAR(s.temperature_c, 20.0 + 0.01 * r / g, 1e-6);
    EXPECT_NEAR(s.temperature_c, 66.06, 0.01);
    EXPECT_EQ(s.austenite, 0.0);
  }
  // 0.2 A: 184 K above ambient, past A_f; the latent heat is paid on the way, then the
  // same balance holds
  {
    SmaState s = MakeSmaState(p);
    for (int i = 0; i < 1000; ++i) StepSmaTail(p, s, 0.2, 1e-3);
    EXPECT_NEAR(s.temperature_c, 20.0 + 0.04 * r / g, 1e-6);
    EXPECT_NEAR(s.temperature_c, 204.2, 0.1);
    EXPECT_EQ(s.austenite, 1.0);
  }
}

TEST(SmaTail, TimeConstantOfTheWire) {
  const SmaParams p;
  const double tau = WireHeatCapacityJk(p) / WireCoolingWk(p);  // 34.3 ms
  EXPECT_NEAR(tau, 0.03428, 1e-4);
  SmaState s = MakeSmaState(p);
  const double i = 0.1;  // stays below A_s: no latent heat in the way
  const double dt_inf = i * i * WireResistanceOhm(p) / WireCoolingWk(p);
  const int steps = static_cast<int>(std::lround(tau / 1e-4));
  for (int k = 0; k < steps; ++k) StepSmaTail(p, s, i, 1e-4);
  EXPECT_NEAR(s.temperature_c - p.ambient_c, dt_inf * (1.0 - std::exp(-steps * 1e-4 / tau)), 1e-6);
  EXPECT_NEAR((s.temperature_c - p.ambient_c) / dt_inf, 1.0 - std::exp(-1.0), 0.01);
}

TEST(SmaTail, PulseTransformsAndCoolingReturns) {
  const SmaParams p;
  SmaState s = MakeSmaState(p);
  // about the wire current at full charge (3.82 V over 15.1 ohm), for 70 ms
  double thrust_sum = 0;
  double max_xi = 0;
  for (int i = 0; i < 70; ++i) {
    thrust_sum += StepSmaTail(p, s, 0.25, 1e-3);
    max_xi = std::max(max_xi, s.austenite);
  }
  EXPECT_GT(s.peak_temperature_c, p.a_f_c);
  EXPECT_EQ(max_xi, 1.0);
  EXPECT_GT(thrust_sum, 0.0);
  EXPECT_GT(s.stroke_rad, 0.5 * p.stroke_max_rad);  // the tail lags by 30 ms
  EXPECT_FALSE(s.burnt);
  for (int i = 0; i < 430; ++i) thrust_sum += StepSmaTail(p, s, 0.0, 1e-3);
  EXPECT_EQ(s.austenite, 0.0);
  EXPECT_NEAR(s.temperature_c, p.ambient_c, 0.5);
  EXPECT_LT(s.stroke_rad, 0.01 * p.stroke_max_rad);
}

TEST(SmaTail, HysteresisOnCooling) {
  const SmaParams p;
  SmaState s = MakeSmaState(p);
  for (int i = 0; i < 2000; ++i) StepSmaTail(p, s, 0.2, 1e-4);  // to ~126 C
  ASSERT_EQ(s.austenite, 1.0);
  // cool in small steps; remember where the reverse transformation starts
  const double dt = 1e-5;
  double prev_t = s.temperature_c;
  double start_t = -1;
  bool checked_between = false;
  for (int i = 0; i < 200000 && s.austenite > 0.0; ++i) {
    StepSmaTail(p, s, 0.0, dt);
    if (start_t < 0 && s.austenite < 1.0) start_t = prev_t;
    if (s.temperature_c < p.a_s_c && s.temperature_c > p.m_s_c + 1.0) {
      // between M_s and A_s: martensite on heating, still austenite on cooling (the latent
      // heat given off once the reverse transformation starts never lifts it this high)
      EXPECT_EQ(s.austenite, 1.0) << s.temperature_c;
      checked_between = true;
    }
    prev_t = s.temperature_c;
  }
  EXPECT_TRUE(checked_between);
  // it began within one small step of M_s (the step cools by ~0.03 K)
  EXPECT_NEAR(start_t, p.m_s_c, 0.1);
  EXPECT_EQ(s.austenite, 0.0);
  EXPECT_LT(s.temperature_c, p.m_f_c + 0.1);
}

TEST(SmaTail, HysteresisSameTemperatureTwoPhases) {
  // hold 80 C (between M_s = 72 and A_s = 88) from both sides
  const SmaParams p;
  const double i80 = std::sqrt((80.0 - p.ambient_c) * WireCoolingWk(p) / WireResistanceOhm(p));
  SmaState heated = MakeSmaState(p);
  for (int i = 0; i < 1000; ++i) StepSmaTail(p, heated, i80, 1e-3);
  EXPECT_NEAR(heated.temperature_c, 80.0, 1e-6);
  EXPECT_EQ(heated.austenite, 0.0);  // from cold: never reached A_s

  SmaState cooled = MakeSmaState(p);
  for (int i = 0; i < 1000; ++i) StepSmaTail(p, cooled, 0.25, 1e-3);
  ASSERT_EQ(cooled.austenite, 1.0);
  for (int i = 0; i < 1000; ++i) StepSmaTail(p, cooled, i80, 1e-3);
  EXPECT_NEAR(cooled.temperature_c, 80.0, 1e-6);
  EXPECT_EQ(cooled.austenite, 1.0);  // from hot: never fell below M_s
}

TEST(SmaTail, LatentHeatSlowsTheHeatingThroughTheTransformation) {
  SmaParams with = MakeDefaultSmaParams();
  SmaParams without = with;
  without.latent_heat_j_kg = 0.0;
  SmaState a = MakeSmaState(with), b = MakeSmaState(without);
  for (int i = 0; i < 15; ++i) {
    StepSmaTail(with, a, 0.25, 1e-3);
    StepSmaTail(without, b, 0.25, 1e-3);
  }
  EXPECT_LT(a.temperature_c, b.temperature_c - 5.0);
}

TEST(SmaTail, BurnsAboveTheLimitAndThenStaysInert) {
  const SmaParams p;
  SmaState s = MakeSmaState(p);
  for (int i = 0; i < 200 && !s.burnt; ++i) StepSmaTail(p, s, 1.0, 1e-3);  // ~2.7 kK target
  EXPECT_TRUE(s.burnt);
  EXPECT_GT(s.peak_temperature_c, p.burn_c);
  for (int i = 0; i < 1000; ++i) StepSmaTail(p, s, 1.0, 1e-3);
  EXPECT_NEAR(s.temperature_c, p.ambient_c, 0.5);  // no more Joule heat
}

}  // namespace
}  // namespace swima::models
