#include "swima/planner/guidance.h"

#include <gtest/gtest.h>

#include <memory>
#include <numbers>

#include "planner_test_util.h"
#include "swima/planner/survey_planner.h"

namespace swima::planner {
using geom::Pose2;
using geom::Vec2;

namespace {

// A dense polyline through the given poses' positions (1 cm apart).
std::vector<PathPoint> Densify(const std::vector<Vec2>& corners) {
  std::vector<PathPoint> path;
  double s = 0.0;
  for (std::size_t k = 0; k + 1 < corners.size(); ++k) {
    const Vec2 a = corners[k];
    const Vec2 b = corners[k + 1];
    const int n = static_cast<int>(std::ceil(geom::Length(b - a) / 0.01));
    const double h = std::atan2(b.y - a.y, b.x - a.x);
    for (int i = (k == 0 ? 0 : 1); i <= n; ++i) {
      const Vec2 p = a + (b - a) * (i / static_cast<double>(n));
      if (!path.empty()) s += geom::Distance(p, path.back().position());
      path.push_back({p.x, p.y, h, s, 0, true});
    }
  }
  return path;
}

void AddArc(std::vector<Vec2>& pts, const Vec2& c, double r, double a0, double a1) {
  const int n = 60;
  for (int i = 1; i <= n; ++i) pts.push_back(c + r * geom::UnitFromAngle(a0 + (a1 - a0) * i / n));
}

class GuidanceConverges : public ::testing::TestWithParam<double> {};

TEST_P(GuidanceConverges, OntoAStraightPathFromALateralOffset) {
  const double offset = GetParam();
  const auto path = Densify({geom::Vec2{0, 0}, geom::Vec2{6, 0}});
  const GuidanceParams params = MakeDefaultGuidanceParams(0.1);  // lookahead 0.2, accept 0.1
  test::Unicycle robot;
  robot.pose = {0.0, offset, 0.0};
  GuidanceState state;
  const double dt = 0.01;
  double heading_ref = 0.0;
  double first_below_x = -1.0;  // where |e| first fell below 2 cm
  double worst_after = 0.0;     // largest |e| from then on
  int steps = 0;
  for (; steps < 40000 && !state.finished; ++steps) {
    if (steps % 10 == 0) {  // 10 Hz tracker and guidance
      const GuidanceOutput out = Guide(path, robot.pose, params, state);
      state = out.next;
      heading_ref = out.heading_ref_rad;
      const double e = std::abs(out.cross_track_m);
      if (first_below_x < 0.0 && e < 0.02) first_below_x = robot.pose.x_m;
      if (first_below_x >= 0.0) worst_after = std::max(worst_after, e);
    }
    robot.Step(heading_ref, dt);
  }
  std::printf(
      "offset %+.2f m: |e| < 0.02 m first at x = %.2f m, worst after that %.4f m, "
      "finished at %.1f s\n",
      offset, first_below_x, worst_after, steps * dt);
  EXPECT_TRUE(state.finished);
  ASSERT_GE(first_below_x, 0.0);
  EXPECT_LT(first_below_x, 3.0);  // settles well before the end of the 6 m path
  EXPECT_LT(worst_after, 0.02);   // and stays settled
  EXPECT_LT(std::abs(robot.pose.y_m), 0.02);
}

INSTANTIATE_TEST_SUITE_P(Offsets, GuidanceConverges, ::testing::Values(0.2, -0.2));

TEST(Guidance, ProgressNeverJumpsBackWherePathsCross) {
  // east along y = 0, loop up and back west at y = 0.6, then south through the first lane at x =
  // 0.7
  std::vector<Vec2> corners = {geom::Vec2{0, 0}, geom::Vec2{2, 0}};
  AddArc(corners, geom::Vec2{2, 0.3}, 0.3, -std::numbers::pi / 2, std::numbers::pi / 2);
  corners.push_back(geom::Vec2{1.0, 0.6});
  AddArc(corners, geom::Vec2{1.0, 0.3}, 0.3, std::numbers::pi / 2, std::numbers::pi);
  corners.push_back(geom::Vec2{0.7, -0.8});
  const auto path = Densify(corners);
  const GuidanceParams params = MakeDefaultGuidanceParams(0.1);
  test::Unicycle robot;
  robot.pose = {0.0, 0.0, 0.0};
  GuidanceState state;
  double last_s = 0.0;
  double heading_ref = 0.0;
  double worst_x_error_crossing = 0.0;
  for (int step = 0; step < 60000 && !state.finished; ++step) {
    if (step % 10 == 0) {
      const GuidanceOutput out = Guide(path, robot.pose, params, state);
      ASSERT_GE(out.next.progress_s_m, last_s);
      last_s = out.next.progress_s_m;
      state = out.next;
      heading_ref = out.heading_ref_rad;
    }
    robot.Step(heading_ref, 0.01);
    if (last_s > 4.0 && std::abs(robot.pose.y_m) < 0.1) {  // at the crossing, second pass
      worst_x_error_crossing = std::max(worst_x_error_crossing, std::abs(robot.pose.x_m - 0.7));
    }
  }
  EXPECT_TRUE(state.finished);
  EXPECT_LT(worst_x_error_crossing, 0.05);  // it went straight through, not along lane 1

  // a pose exactly on the first lane does not pull progress back from the second pass
  GuidanceState late;
  late.progress_index = path.size() - 100;
  late.progress_s_m = path[late.progress_index].s_m;
  const GuidanceOutput out = Guide(path, {0.7, 0.0, -std::numbers::pi / 2}, params, late);
  EXPECT_GE(out.next.progress_index, late.progress_index);
}

TEST(Guidance, FollowsAPlannedSurveyPathToItsEnd) {
  const PondDef def = MakeDefaultPondDef();
  const double radius = 0.12;  // planned with margin over the robot's ~0.107 m at 12 deg/s
  const SurveyPlanner planner(std::make_shared<const PondSnapshot>(def), PlannerConfig{});
  SurveyDef survey = MakeDefaultSurveyDef();
  survey.retrieval = Pose2{0.3, 1.5, std::numbers::pi};
  const auto agents = test::DefaultAgents(8, radius);
  const SurveyPlan plan = planner.Plan(survey, agents);
  const AgentPlan& agent = plan.agents[3];
  ASSERT_EQ(agent.status, PlanStatus::kOk);
  const GuidanceParams params = MakeDefaultGuidanceParams(radius);
  test::Unicycle robot;
  robot.pose = agents[3].start;
  GuidanceState state;
  double heading_ref = 0.0;
  double sum_lane_error = 0.0;
  int lane_samples = 0;
  double min_clearance = 1e9;
  int step = 0;
  for (; step < 200000 && !state.finished; ++step) {
    if (step % 10 == 0) {
      const GuidanceOutput out = Guide(agent.path, robot.pose, params, state);
      state = out.next;
      heading_ref = out.heading_ref_rad;
      if (out.on_lane) {
        sum_lane_error += std::abs(out.cross_track_m);
        ++lane_samples;
      }
    }
    robot.Step(heading_ref, 0.01);
    min_clearance = std::min(min_clearance, test::IndependentClearance(def, robot.pose.position()));
  }
  const double mean_lane_error = sum_lane_error / std::max(1, lane_samples);
  std::printf("followed %.2f m in %.0f s: mean |e| on lanes %.4f m, min clearance %.3f m\n",
              agent.path_length_m, step * 0.01, mean_lane_error, min_clearance);
  EXPECT_TRUE(state.finished);
  EXPECT_LT(mean_lane_error, 0.02);
  EXPECT_GT(min_clearance, 0.02);  // the 40 mm hull never touches a wall or the obstacle
}

TEST(Guidance, RejectsBadInput) {
  const std::vector<PathPoint> empty;
  EXPECT_THROW(Guide(empty, {}, GuidanceParams{}, GuidanceState{}), std::invalid_argument);
}

}  // namespace
}  // namespace swima::planner
