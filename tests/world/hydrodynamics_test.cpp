// Tests of the hull hydrodynamics against hand-computed values, and of the Pond's
// integration of them: the steady speed and turn rate where thrust balances drag.
#include "world/hydrodynamics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "world/pond.h"

namespace swima::world {
namespace {

// Root of f on [lo, hi] by bisection; f(lo) and f(hi) must differ in sign.
double Bisect(const std::function<double(double)>& f, double lo, double hi) {
  double flo = f(lo);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double fm = f(mid);
    if ((fm < 0) == (flo < 0)) {
      lo = mid;
      flo = fm;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

PondDef BigCalmPond() {
  PondDef def;
  def.boundary = {{0, 0}, {2.5, 0}, {2.5, 2.5}, {0, 2.5}};
  def.hydro.disturbance_torque_nm = 0.0;  // no random yaw torque: a clean balance
  return def;
}

TEST(Hydrodynamics, DraftFromBuoyancy) {
  const HullParams h = MakeDefaultHullParams();
  const HydroParams w = MakeDefaultHydroParams();
  // 0.9 g over 40 mm x 16 mm of water: 1.409 mm
  EXPECT_NEAR(HullDraftM(h, w), 0.9e-3 / (998.0 * 0.04 * 0.016), 1e-15);
  EXPECT_NEAR(HullDraftM(h, w), 1.409e-3, 1e-6);
}

TEST(Hydrodynamics, SurgeDragByHand) {
  const HullParams h;
  const HydroParams w;
  // skin: 0.664 rho L W sqrt(nu / L) = 2.12055e-3; form: 0.5 rho Cd W draft = 0.01125
  const double k_skin = 0.664 * 998.0 * 0.04 * 0.016 * std::sqrt(1e-6 / 0.04);
  const double k_form = 0.01125;
  const double v = 0.0224;  // the paper's 22.4 mm/s
  const BodyWrench d = HydroDrag(h, w, {v, 0.0, 0.0});
  EXPECT_NEAR(d.surge_n, -(k_skin * std::pow(v, 1.5) + k_form * v * v), 1e-15);
  EXPECT_NEAR(d.surge_n, -1.2754e-5, 1e-9);
  EXPECT_EQ(d.sway_n, 0.0);
  EXPECT_EQ(d.yaw_nm, 0.0);
  // odd in the velocity
  const BodyWrench back = HydroDrag(h, w, {-v, 0.0, 0.0});
  EXPECT_NEAR(back.surge_n, -d.surge_n, 1e-18);
  // zero at rest
  const BodyWrench rest = HydroDrag(h, w, {0.0, 0.0, 0.0});
  EXPECT_EQ(rest.surge_n, 0.0);
  EXPECT_EQ(rest.sway_n, 0.0);
  EXPECT_EQ(rest.yaw_nm, 0.0);
}

TEST(Hydrodynamics, SwayAndYawDragByHand) {
  const HullParams h;
  const HydroParams w;
  // sway at 10 mm/s: skin with sqrt(nu / W), form 0.5 rho 1.2 L draft
  const double k_skin = 0.664 * 998.0 * 0.04 * 0.016 * std::sqrt(1e-6 / 0.016);
  const double k_form = 0.5 * 998.0 * 1.2 * 0.04 * HullDraftM(h, w);
  const BodyWrench s = HydroDrag(h, w, {0.0, 0.01, 0.0});
  EXPECT_NEAR(s.sway_n, -(k_skin * 1e-3 + k_form * 1e-4), 1e-15);
  EXPECT_NEAR(s.sway_n, -6.728e-6, 1e-9);
  // yaw: 20 x rho 1.2 draft L^4 / 64 = 1.35e-6 N m s^2; at 0.2 rad/s: 5.40e-8 N m
  const BodyWrench y = HydroDrag(h, w, {0.0, 0.0, 0.2});
  EXPECT_NEAR(y.yaw_nm, -1.35e-6 * 0.04, 1e-10 * 0.04);
  EXPECT_NEAR(HydroDrag(h, w, {0.0, 0.0, -0.2}).yaw_nm, 1.35e-6 * 0.04, 1e-10 * 0.04);
  // sideways is harder than ahead
  EXPECT_LT(s.sway_n, HydroDrag(h, w, {0.01, 0.0, 0.0}).surge_n);
}

TEST(Hydrodynamics, TailThrustWrench) {
  const HullParams h;  // tails 4 mm either side of the axis
  const BodyWrench both = TailThrust(h, 1e-5, 1e-5);
  EXPECT_NEAR(both.surge_n, 2e-5, 1e-18);
  EXPECT_EQ(both.sway_n, 0.0);
  EXPECT_NEAR(both.yaw_nm, 0.0, 1e-20);
  // tail 1 is on the right: alone it turns the hull left (counter-clockwise, positive)
  const BodyWrench right = TailThrust(h, 2e-5, 0.0);
  EXPECT_NEAR(right.yaw_nm, 0.004 * 2e-5, 1e-20);
  const BodyWrench left = TailThrust(h, 0.0, 2e-5);
  EXPECT_NEAR(left.yaw_nm, -0.004 * 2e-5, 1e-20);
}

TEST(Hydrodynamics, DisturbanceIsOrnsteinUhlenbeckWithTheGivenSpread) {
  const HydroParams w;  // 5e-8 N m, 1 s
  DisturbanceState s;
  util::Rng rng(17);
  double sum = 0, sum2 = 0, lag1 = 0, prev = 0;
  const int n = 2000000;  // 2000 s at 1 ms: 2000 correlation times
  for (int i = 0; i < n; ++i) {
    const double x = StepDisturbance(w, s, 1e-3, rng);
    sum += x;
    sum2 += x * x;
    lag1 += x * prev;
    prev = x;
  }
  const double sd = std::sqrt(sum2 / n);
  EXPECT_NEAR(sd, 3.5e-8, 0.35e-8);
  EXPECT_NEAR(sum / n, 0.0, 1e-8);
  EXPECT_GT(lag1 / sum2, 0.99);  // strongly correlated from one ms to the next
  HydroParams calm = w;
  calm.disturbance_torque_nm = 0.0;
  DisturbanceState c;
  EXPECT_EQ(StepDisturbance(calm, c, 1e-3, rng), 0.0);
}

TEST(DragThrustBalance, SteadySurgeSpeedInThePond) {
  const PondDef def = BigCalmPond();
  const double thrust_per_tail = 0.64e-5;  // 12.8 uN in all, about the paper's swimming speed
  const double total = 2 * thrust_per_tail;
  const double v_star = Bisect(
      [&](double v) {
        return HydroDrag(def.hull, def.hydro, {v, 0.0, 0.0}).surge_n + total;
      },
      0.0, 1.0);
  EXPECT_NEAR(HydroDrag(def.hull, def.hydro, {v_star, 0, 0}).surge_n, -total, 1e-12);
  EXPECT_NEAR(v_star, 0.0224, 0.001);  // hand value above: 12.75 uN at 22.4 mm/s

  Pond pond(def);
  const BodyId id = pond.AddSwimmer(0.3, 1.25, 0.0);
  pond.SetThrust(id, thrust_per_tail, thrust_per_tail);
  for (int i = 0; i < 15000; ++i) pond.Step(1e-3);  // 15 s, ~16 time constants
  const BodyState st = pond.State(id);
  EXPECT_NEAR(st.surge_m_s, v_star, 0.02 * v_star);
  EXPECT_NEAR(st.vx_m_s, v_star, 0.02 * v_star);
  EXPECT_NEAR(st.vy_m_s, 0.0, 1e-4);
  EXPECT_NEAR(st.psi_rad, 0.0, 1e-4);
  EXPECT_NEAR(st.y_m, 1.25, 1e-3);
  EXPECT_GT(st.x_m, 0.3 + 0.25);
  EXPECT_EQ(pond.WallContacts(id), 0u);
}

TEST(DragThrustBalance, SteadySurgeSpeedAtAnotherThrustAndHeading) {
  const PondDef def = BigCalmPond();
  const double total = 4e-5;
  const double v_star = Bisect(
      [&](double v) {
        return HydroDrag(def.hull, def.hydro, {v, 0.0, 0.0}).surge_n + total;
      },
      0.0, 1.0);
  Pond pond(def);
  const double psi = 0.75;
  const BodyId id = pond.AddSwimmer(0.4, 0.4, psi);
  pond.SetThrust(id, total / 2, total / 2);
  for (int i = 0; i < 12000; ++i) pond.Step(1e-3);
  const BodyState st = pond.State(id);
  EXPECT_NEAR(st.surge_m_s, v_star, 0.02 * v_star);
  EXPECT_NEAR(std::atan2(st.vy_m_s, st.vx_m_s), psi, 1e-3);
}

TEST(DragThrustBalance, SteadyYawRateInThePond) {
  const PondDef def = BigCalmPond();
  const double t1 = 2e-5;  // tail 1 only: 8e-8 N m to the left
  const double torque = TailThrust(def.hull, t1, 0.0).yaw_nm;
  const double r_star = Bisect(
      [&](double r) {
        return HydroDrag(def.hull, def.hydro, {0.0, 0.0, r}).yaw_nm + torque;
      },
      0.0, 10.0);
  EXPECT_NEAR(r_star, std::sqrt(8e-8 / 1.35e-6), 1e-4);  // 0.2434 rad/s = 13.9 deg/s

  Pond pond(def);
  const BodyId id = pond.AddSwimmer(1.25, 1.25, 0.0);
  pond.SetThrust(id, t1, 0.0);
  for (int i = 0; i < 5000; ++i) pond.Step(1e-3);  // yaw time constant ~0.2 s
  const BodyState st = pond.State(id);
  EXPECT_NEAR(st.yaw_rate_rad_s, r_star, 0.02 * r_star);
  // and the other way round with tail 2
  Pond pond2(def);
  const BodyId id2 = pond2.AddSwimmer(1.25, 1.25, 0.0);
  pond2.SetThrust(id2, 0.0, t1);
  for (int i = 0; i < 5000; ++i) pond2.Step(1e-3);
  EXPECT_NEAR(pond2.State(id2).yaw_rate_rad_s, -r_star, 0.02 * r_star);
}

TEST(DragThrustBalance, DriftsWithTheCurrent) {
  PondDef def = BigCalmPond();
  def.hydro.current_x_m_s = 0.01;
  def.hydro.current_y_m_s = -0.005;
  Pond pond(def);
  const BodyId id = pond.AddSwimmer(1.25, 1.25, 0.3);
  for (int i = 0; i < 30000; ++i) pond.Step(1e-3);
  const BodyState st = pond.State(id);
  // no thrust: it comes to rest relative to the water
  EXPECT_NEAR(st.vx_m_s, 0.01, 0.0005);
  EXPECT_NEAR(st.vy_m_s, -0.005, 0.0005);
  EXPECT_GT(st.x_m, 1.25 + 0.1);
}

}  // namespace
}  // namespace swima::world
