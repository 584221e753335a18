// Tests of the Box2D pond: walls and obstacles stop a swimmer and are counted, held bodies
// stay put, the SI <-> Box2D unit boundary, the polygon helpers.
#include "world/pond.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "world/units.h"

namespace swima::world {
namespace {

PondDef Box(double size_m) {
  PondDef def;
  def.boundary = {{0, 0}, {size_m, 0}, {size_m, size_m}, {0, size_m}};
  def.hydro.disturbance_torque_nm = 0.0;
  return def;
}

TEST(Units, RoundTripAndScale) {
  for (double m : {0.0, 0.04, 1.0, 2.5, -0.3, 123.456}) {
    EXPECT_DOUBLE_EQ(units::FromBox2dLength(units::ToBox2dLength(m)), m);
  }
  EXPECT_DOUBLE_EQ(units::ToBox2dLength(0.04), 4.0);  // a Swima is 4 cm
  EXPECT_DOUBLE_EQ(units::ToBox2dMass(0.9e-3), 0.9);  // and 0.9 g
  EXPECT_DOUBLE_EQ(units::ToBox2dForce(1.0), 1e5);    // 1 N = 1e5 g cm / s^2
  EXPECT_DOUBLE_EQ(units::ToBox2dTorque(1.0), 1e7);   // 1 N m = 1e7 g cm^2 / s^2
  EXPECT_DOUBLE_EQ(units::ToBox2dInertia(1.0), 1e7);  // 1 kg m^2 = 1e7 g cm^2
  // consistency: force / mass is an acceleration in cm/s^2 = 100 x m/s^2
  EXPECT_DOUBLE_EQ(units::ToBox2dForce(2.0) / units::ToBox2dMass(1.0), units::ToBox2dLength(2.0));
  // torque / inertia is an angular acceleration, the same in both systems
  EXPECT_DOUBLE_EQ(units::ToBox2dTorque(3.0) / units::ToBox2dInertia(1.5), 2.0);
  static_assert(units::ToBox2dLength(1.0) == 100.0);
}

TEST(Pond, RejectsDegeneratePolygons) {
  PondDef def;
  def.boundary = {{0, 0}, {1, 0}};
  EXPECT_THROW({ Pond pond(def); }, std::invalid_argument);
  def = Box(1.0);
  def.obstacles.push_back({{0.2, 0.2}, {0.3, 0.2}});
  EXPECT_THROW({ Pond pond(def); }, std::invalid_argument);
}

TEST(Pond, DenseIdsAndInitialState) {
  Pond pond(Box(1.0));
  const BodyId a = pond.AddSwimmer(0.2, 0.3, 0.5);
  const BodyId b = pond.AddSwimmer(0.7, 0.6, -1.0);
  EXPECT_EQ(a.index, 0u);
  EXPECT_EQ(b.index, 1u);
  EXPECT_EQ(pond.SwimmerCount(), 2u);
  const BodyState s = pond.State(b);
  EXPECT_NEAR(s.x_m, 0.7, 1e-6);
  EXPECT_NEAR(s.y_m, 0.6, 1e-6);
  EXPECT_NEAR(s.psi_rad, -1.0, 1e-6);
  EXPECT_EQ(s.vx_m_s, 0.0);
  EXPECT_THROW(pond.State(BodyId{2}), std::out_of_range);
}

TEST(Pond, BodyPushedAtAWallStopsThere) {
  Pond pond(Box(0.3));
  const BodyId id = pond.AddSwimmer(0.15, 0.15, 0.0);
  pond.SetThrust(id, 5e-5, 5e-5);  // ~75 mm/s terminal speed: at the wall in ~2 s
  double max_x = 0;
  for (int i = 0; i < 10000; ++i) {
    pond.Step(1e-3);
    max_x = std::max(max_x, pond.State(id).x_m);
  }
  const BodyState st = pond.State(id);
  // the bow (20 mm ahead of the centre) rests against the wall at x = 0.3
  EXPECT_LT(max_x, 0.3 - 0.02 + 1e-3);
  EXPECT_GT(st.x_m, 0.3 - 0.02 - 2e-3);
  EXPECT_NEAR(st.vx_m_s, 0.0, 1e-3);
  EXPECT_GT(pond.WallContacts(id), 0u);
  EXPECT_EQ(pond.ObstacleContacts(id), 0u);
  EXPECT_TRUE(geom::PointInPolygon({st.x_m, st.y_m}, pond.Def().boundary));
}

TEST(Pond, ObstacleContactsAreCountedApartFromWalls) {
  PondDef def = Box(1.0);
  def.obstacles.push_back({{0.5, 0.4}, {0.6, 0.4}, {0.6, 0.6}, {0.5, 0.6}});
  Pond pond(def);
  const BodyId id = pond.AddSwimmer(0.3, 0.5, 0.0);
  const BodyId other = pond.AddSwimmer(0.3, 0.15, 0.0);  // swims below the obstacle
  pond.SetThrust(id, 5e-5, 5e-5);
  pond.SetThrust(other, 1e-5, 1e-5);
  for (int i = 0; i < 8000; ++i) pond.Step(1e-3);
  const BodyState st = pond.State(id);
  EXPECT_GT(pond.ObstacleContacts(id), 0u);
  EXPECT_EQ(pond.WallContacts(id), 0u);
  EXPECT_LT(st.x_m, 0.5 - 0.02 + 1e-3);  // stopped at the obstacle's face
  EXPECT_GT(st.x_m, 0.5 - 0.02 - 5e-3);
  EXPECT_EQ(pond.ObstacleContacts(other), 0u);
  EXPECT_GT(pond.State(other).x_m, 0.4);
}

TEST(Pond, HeldBodiesDoNotMove) {
  Pond pond(Box(1.0));
  const BodyId id = pond.AddSwimmer(0.5, 0.5, 0.2);
  pond.SetHeld(id, true);
  pond.SetThrust(id, 5e-5, 1e-5);  // thrust and torque while held
  for (int i = 0; i < 3000; ++i) pond.Step(1e-3);
  BodyState st = pond.State(id);
  EXPECT_NEAR(st.x_m, 0.5, 1e-6);
  EXPECT_NEAR(st.y_m, 0.5, 1e-6);
  EXPECT_NEAR(st.psi_rad, 0.2, 1e-6);
  EXPECT_EQ(st.vx_m_s, 0.0);
  EXPECT_EQ(st.yaw_rate_rad_s, 0.0);
  // released, it goes
  pond.SetHeld(id, false);
  for (int i = 0; i < 1000; ++i) pond.Step(1e-3);
  st = pond.State(id);
  EXPECT_GT(st.surge_m_s, 0.01);
  EXPECT_GT(st.psi_rad, 0.2);  // tail 1 pushes harder: a left turn
}

TEST(Pond, HoldingStopsAMovingBody) {
  Pond pond(Box(1.0));
  const BodyId id = pond.AddSwimmer(0.3, 0.5, 0.0);
  pond.SetThrust(id, 3e-5, 3e-5);
  for (int i = 0; i < 1000; ++i) pond.Step(1e-3);
  ASSERT_GT(pond.State(id).vx_m_s, 0.01);
  pond.SetHeld(id, true);
  const double x = pond.State(id).x_m;
  for (int i = 0; i < 1000; ++i) pond.Step(1e-3);
  EXPECT_NEAR(pond.State(id).x_m, x, 1e-6);
}

TEST(Pond, SameSeedSameDisturbedPath) {
  PondDef def = Box(2.5);
  def.hydro = MakeDefaultHydroParams();  // with the random yaw torque
  def.seed = 5;
  auto run = [&](uint64_t seed) {
    PondDef d = def;
    d.seed = seed;
    Pond pond(d);
    const BodyId id = pond.AddSwimmer(1.25, 1.25, 0.0);
    pond.SetThrust(id, 0.64e-5, 0.64e-5);
    for (int i = 0; i < 5000; ++i) pond.Step(1e-3);
    return pond.State(id);
  };
  const BodyState a = run(5), b = run(5), c = run(6);
  EXPECT_EQ(a.x_m, b.x_m);
  EXPECT_EQ(a.psi_rad, b.psi_rad);
  EXPECT_NE(a.psi_rad, c.psi_rad);
  EXPECT_NE(a.psi_rad, 0.0);  // the disturbance turns it
}

}  // namespace
}  // namespace swima::world
