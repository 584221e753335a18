#include "swima/planner/pond_snapshot.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "planner_test_util.h"

namespace swima::planner {
using geom::Vec2;

namespace {

TEST(PondSnapshot, GridAgreesWithIndependentClearance) {
  const PondDef def = MakeDefaultPondDef();
  const PondSnapshot pond(def);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(-0.1, 4.1);
  std::uniform_real_distribution<double> uy(-0.1, 3.1);
  int free_count = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec2 p{ux(rng), uy(rng)};
    for (double extra : {0.0, 0.0075, 0.04}) {
      const double c = test::IndependentClearance(def, p);
      if (std::abs(c - (def.clearance_m + extra)) < 1e-9) continue;  // on the fence
      const bool expect = c >= def.clearance_m + extra;
      ASSERT_EQ(pond.IsFree(p, extra), expect) << p.x << ", " << p.y << " extra " << extra;
      free_count += expect ? 1 : 0;
    }
    ASSERT_NEAR(pond.SignedDistance(p), test::IndependentClearance(def, p), 1e-12);
  }
  EXPECT_GT(free_count, 20000);  // most of the pond is water
}

TEST(PondSnapshot, FreeIntervalsMatchPointTests) {
  const PondDef def = MakeDefaultPondDef();
  const PondSnapshot pond(def);
  const Vec2 o{0.0, 1.55};
  const Vec2 d{1.0, 0.0};
  const auto free = pond.FreeIntervals(o, d);
  ASSERT_EQ(free.size(), 2u);  // the obstacle splits the line
  EXPECT_NEAR(free[0].lo, 0.03, 1e-9);
  EXPECT_NEAR(free[0].hi, 1.7 - 0.03, 1e-9);
  EXPECT_NEAR(free[1].lo, 2.3 + 0.03, 1e-9);
  EXPECT_NEAR(free[1].hi, 4.0 - 0.03, 1e-9);
}

TEST(PondSnapshot, RejectsBadDefinitions) {
  PondDef def = MakeDefaultPondDef();
  def.clearance_m = -0.1;
  EXPECT_THROW(PondSnapshot{def}, std::invalid_argument);
  PondDef flat;
  flat.boundary = {{0, 0}, {1, 0}};
  EXPECT_THROW(PondSnapshot{flat}, std::invalid_argument);
}

}  // namespace
}  // namespace swima::planner
