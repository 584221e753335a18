#include "swima/planner/transit_planner.h"

#include <gtest/gtest.h>

#include <memory>
#include <numbers>

#include "geom/shapes.h"
#include "planner_test_util.h"

namespace swima::planner {
using geom::Pose2;
using geom::Vec2;

namespace {

std::vector<Vec2> Points(const TransitResult& r) {
  std::vector<Vec2> pts;
  for (const Pose2& p : r.poses) pts.push_back(p.position());
  return pts;
}

// The default pond plus a closed box of four walls around (3.2, 2.2).
PondDef PondWithEnclosure() {
  PondDef def = MakeDefaultPondDef();
  def.obstacles.push_back(geom::MakeRectangle(geom::Vec2{3.2, 2.55}, 0.8, 0.1));
  def.obstacles.push_back(geom::MakeRectangle(geom::Vec2{3.2, 1.85}, 0.8, 0.1));
  def.obstacles.push_back(geom::MakeRectangle(geom::Vec2{2.85, 2.2}, 0.1, 0.8));
  def.obstacles.push_back(geom::MakeRectangle(geom::Vec2{3.55, 2.2}, 0.1, 0.8));
  return def;
}

TEST(TransitPlanner, ValidSegmentCountWorkaroundCountsTheDubinsLength) {
  const auto pond = std::make_shared<const PondSnapshot>(MakeDefaultPondDef());
  const TransitPlanner planner(pond, TransitParams{}, 1);
  // the goal 5 cm behind the start with the same heading: a full loop of about 2 pi R
  const SegmentCounts c = planner.MotionCheckSegments({1.0, 1.0, 0.0}, {0.95, 1.0, 0.0}, 0.1);
  std::printf("loop %.3f m: patched %u segments, stock %u (resolution %.4f m)\n", c.dubins_length_m,
              c.patched, c.stock, c.resolution_m);
  EXPECT_GT(c.dubins_length_m, 0.6);
  EXPECT_GE(c.patched, static_cast<unsigned>(c.dubins_length_m / c.resolution_m));
  EXPECT_LT(4 * c.stock, c.patched);  // the stock count would check the loop far too sparsely
}

TEST(TransitPlanner, DirectCurveWhereTheWaterIsOpen) {
  const PondDef def = MakeDefaultPondDef();
  const TransitPlanner planner(std::make_shared<const PondSnapshot>(def), TransitParams{}, 1);
  const Pose2 from{0.5, 0.5, 0.0};
  const Pose2 to{1.0, 0.9, std::numbers::pi};
  const TransitResult r = planner.Plan(from, to, 0.1, 1);
  ASSERT_EQ(r.status, TransitStatus::kOk);
  EXPECT_FALSE(r.sampled);
  EXPECT_NEAR(r.length_m, planner.DubinsLength(from, to, 0.1), 1e-9);
  EXPECT_NEAR(r.poses.front().x_m, from.x_m, 1e-12);
  EXPECT_NEAR(r.poses.back().y_m, to.y_m, 1e-12);
  for (std::size_t i = 1; i < r.poses.size(); ++i) {
    EXPECT_LE(geom::Distance(r.poses[i].position(), r.poses[i - 1].position()), 0.0100001);
  }
}

TEST(TransitPlanner, DetourAroundTheObstacleClearsItEveryTwoMillimetres) {
  const PondDef def = MakeDefaultPondDef();
  const TransitPlanner planner(std::make_shared<const PondSnapshot>(def), TransitParams{}, 1);
  // straight through the 0.6 m x 0.4 m obstacle in the middle is blocked
  const Pose2 from{1.4, 1.5, 0.0};
  const Pose2 to{2.6, 1.5, 0.0};
  EXPECT_EQ(planner.Plan(from, to, 0.1, 1, TransitMode::kDirectOnly).status,
            TransitStatus::kNoSolution);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const TransitResult r = planner.Plan(from, to, 0.1, seed);
    ASSERT_EQ(r.status, TransitStatus::kOk) << "seed " << seed;
    EXPECT_TRUE(r.sampled);
    EXPECT_GE(test::MinClearanceAlong(def, Points(r), 0.002), def.clearance_m) << "seed " << seed;
    EXPECT_GT(r.length_m, 1.2);
  }
}

TEST(TransitPlanner, SameSeedSamePathOtherSeedOtherPath) {
  const auto pond = std::make_shared<const PondSnapshot>(MakeDefaultPondDef());
  const TransitPlanner planner(pond, TransitParams{}, 1);
  const Pose2 from{1.4, 1.45, 0.0};
  const Pose2 to{2.6, 1.55, 0.0};
  const TransitResult a = planner.Plan(from, to, 0.1, 42, TransitMode::kSamplingOnly);
  const TransitResult b = planner.Plan(from, to, 0.1, 42, TransitMode::kSamplingOnly);
  const TransitResult c = planner.Plan(from, to, 0.1, 43, TransitMode::kSamplingOnly);
  ASSERT_EQ(a.status, TransitStatus::kOk);
  ASSERT_EQ(c.status, TransitStatus::kOk);
  ASSERT_EQ(a.poses.size(), b.poses.size());
  for (std::size_t i = 0; i < a.poses.size(); ++i) {
    ASSERT_EQ(a.poses[i].x_m, b.poses[i].x_m);
    ASSERT_EQ(a.poses[i].y_m, b.poses[i].y_m);
  }
  EXPECT_NE(a.length_m, c.length_m);
}

TEST(TransitPlanner, UnreachableGoalIsAStatus) {
  const PondDef def = PondWithEnclosure();
  TransitParams params;
  params.max_iterations = 3000;
  const TransitPlanner planner(std::make_shared<const PondSnapshot>(def), params, 1);
  const TransitResult r = planner.Plan({0.5, 0.5, 0.0}, {3.2, 2.2, 0.0}, 0.1, 1);
  EXPECT_EQ(r.status, TransitStatus::kNoSolution);
  EXPECT_TRUE(r.poses.empty());
  EXPECT_GE(r.windows_tried, 1u);  // the sampling planner ran, up to the pond-wide window
  // a goal inside an obstacle is refused before planning
  EXPECT_EQ(planner.Plan({0.5, 0.5, 0.0}, {2.0, 1.5, 0.0}, 0.1, 1).status,
            TransitStatus::kInvalidGoal);
  EXPECT_EQ(planner.Plan({0.01, 0.5, 0.0}, {1.0, 1.0, 0.0}, 0.1, 1).status,
            TransitStatus::kInvalidStart);
  EXPECT_THROW(planner.Plan({0.5, 0.5, 0.0}, {1.0, 1.0, 0.0}, 0.0, 1), std::invalid_argument);
}

}  // namespace
}  // namespace swima::planner
