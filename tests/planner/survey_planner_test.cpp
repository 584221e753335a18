#include "swima/planner/survey_planner.h"

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <numbers>
#include <set>
#include <thread>

#include "geom/polygon.h"
#include "geom/segment.h"
#include "geom/shapes.h"
#include "planner_test_util.h"

namespace swima::planner {
using geom::Pose2;
using geom::Vec2;

namespace {

std::vector<Vec2> Points(const AgentPlan& plan) {
  std::vector<Vec2> pts;
  for (const PathPoint& p : plan.path) pts.push_back(p.position());
  return pts;
}

SurveyPlan PlanDefault(std::uint64_t seed, bool retrieval = true, unsigned threads = 1) {
  PlannerConfig config;
  config.seed = seed;
  config.threads = threads;
  const SurveyPlanner planner(std::make_shared<const PondSnapshot>(MakeDefaultPondDef()), config);
  SurveyDef survey = MakeDefaultSurveyDef();
  if (retrieval) survey.retrieval = Pose2{0.3, 1.5, std::numbers::pi};
  return planner.Plan(survey, test::DefaultAgents(8));
}

TEST(SurveyPlanner, DefaultSurveyPathsClearEverythingAtTwoMillimetres) {
  const PondDef def = MakeDefaultPondDef();
  const SurveyPlan plan = PlanDefault(1);
  ASSERT_EQ(plan.agents.size(), 8u);
  std::set<std::uint32_t> swept;
  unsigned sampled = 0;
  for (const AgentPlan& a : plan.agents) {
    std::printf(
        "agent %u: %s lanes %u turns %u detours %u length %.2f m (lanes %.2f) direct %u "
        "sampled %u skipped %zu\n",
        a.agent_id, PlanStatusName(a.status), a.lane_count, a.turn_count, a.detour_count,
        a.path_length_m, a.lane_length_m, a.direct_transits, a.sampled_transits,
        a.skipped_lane_ids.size());
    EXPECT_EQ(a.status, PlanStatus::kOk) << a.agent_id;
    EXPECT_TRUE(a.reaches_retrieval);
    EXPECT_GE(test::MinClearanceAlong(def, Points(a), 0.002), def.clearance_m) << a.agent_id;
    sampled += a.sampled_transits;
    // dense, monotone arc length, flags consistent
    for (std::size_t i = 1; i < a.path.size(); ++i) {
      const double d = geom::Distance(a.path[i].position(), a.path[i - 1].position());
      ASSERT_LE(d, 0.0100001);
      ASSERT_NEAR(a.path[i].s_m - a.path[i - 1].s_m, d, 1e-9);
      ASSERT_EQ(a.path[i].on_lane, a.path[i].lane_id != kNoLane);
    }
    EXPECT_NEAR(a.path.back().s_m, a.path_length_m, 1e-9);
    EXPECT_NEAR(a.lane_length_m + a.transit_length_m, a.path_length_m, 1e-9);
    EXPECT_EQ(a.lane_count, a.lane_ids.size());
    for (std::uint32_t id : a.lane_ids) EXPECT_TRUE(swept.insert(id).second);
  }
  EXPECT_EQ(swept.size(), plan.lanes.size());  // every lane swept exactly once
  EXPECT_GT(sampled, 0u);                      // the obstacle needs the sampling planner
  EXPECT_EQ(plan.status, PlanStatus::kOk);
}

TEST(SurveyPlanner, SameSeedSamePaths) {
  const SurveyPlan a = PlanDefault(7);
  const SurveyPlan b = PlanDefault(7, true, 2);  // two threads: same paths
  ASSERT_EQ(a.agents.size(), b.agents.size());
  for (std::size_t k = 0; k < a.agents.size(); ++k) {
    const auto& pa = a.agents[k].path;
    const auto& pb = b.agents[k].path;
    ASSERT_EQ(pa.size(), pb.size()) << "agent " << k;
    for (std::size_t i = 0; i < pa.size(); ++i) {
      ASSERT_EQ(pa[i].x_m, pb[i].x_m);
      ASSERT_EQ(pa[i].y_m, pb[i].y_m);
      ASSERT_EQ(pa[i].on_lane, pb[i].on_lane);
    }
  }
}

TEST(SurveyPlanner, SweptLanesCoverTheRegion) {
  const PondDef def = MakeDefaultPondDef();
  const SurveyDef survey = MakeDefaultSurveyDef();
  const SurveyPlan plan = PlanDefault(1, false);
  // lane pieces as actually driven (after any end trims)
  std::vector<std::pair<Vec2, Vec2>> swept;
  for (const AgentPlan& a : plan.agents) {
    for (std::size_t i = 0; i < a.path.size();) {
      if (!a.path[i].on_lane) {
        ++i;
        continue;
      }
      std::size_t j = i;
      while (j + 1 < a.path.size() && a.path[j + 1].lane_id == a.path[i].lane_id) ++j;
      swept.emplace_back(a.path[i].position(), a.path[j].position());
      i = j + 1;
    }
  }
  int inside = 0;
  int covered = 0;
  for (double x = 0.005; x < 4.0; x += 0.01) {
    for (double y = 0.005; y < 3.0; y += 0.01) {
      const Vec2 p{x, y};
      if (!geom::PointInPolygon(p, survey.region) || geom::PointInPolygon(p, def.obstacles[0]))
        continue;
      ++inside;
      for (const auto& [a, b] : swept) {
        if (geom::DistanceToSegment(p, a, b) <= 0.5 * survey.swath_m) {
          ++covered;
          break;
        }
      }
    }
  }
  const double fraction = static_cast<double>(covered) / inside;
  std::printf("swept coverage: %.2f %%\n", 100 * fraction);
  EXPECT_GE(fraction, 0.97);
}

TEST(SurveyPlanner, ReplanAfterLosingAnAgent) {
  PlannerConfig config;
  const SurveyPlanner planner(std::make_shared<const PondSnapshot>(MakeDefaultPondDef()), config);
  const SurveyDef survey = MakeDefaultSurveyDef();
  std::vector<AgentSpec> agents = test::DefaultAgents(4);
  const SurveyPlan first = planner.Plan(survey, agents);
  // each agent swept its first lane; agent 102 is lost
  std::vector<std::uint32_t> done;
  for (const AgentPlan& a : first.agents) done.push_back(a.lane_ids.front());
  std::vector<AgentSpec> survivors;
  for (const AgentSpec& a : agents) {
    if (a.id != 102) survivors.push_back(a);
  }
  const SurveyPlan second = planner.Replan(survey, first, done, survivors);
  ASSERT_EQ(second.agents.size(), 3u);
  std::set<std::uint32_t> swept;
  for (const AgentPlan& a : second.agents) {
    EXPECT_NE(a.status, PlanStatus::kNoSolution);
    for (std::uint32_t id : a.lane_ids) EXPECT_TRUE(swept.insert(id).second);
    for (std::uint32_t id : a.skipped_lane_ids) swept.insert(id);
  }
  EXPECT_EQ(swept.size() + done.size(), first.lanes.size());
  for (std::uint32_t id : done) EXPECT_EQ(swept.count(id), 0u);
}

TEST(SurveyPlanner, EnclosedStartIsNoSolutionNotAnException) {
  PondDef def = MakeDefaultPondDef();
  def.obstacles.push_back(geom::MakeRectangle(geom::Vec2{3.2, 2.55}, 0.8, 0.1));
  def.obstacles.push_back(geom::MakeRectangle(geom::Vec2{3.2, 1.85}, 0.8, 0.1));
  def.obstacles.push_back(geom::MakeRectangle(geom::Vec2{2.85, 2.2}, 0.1, 0.8));
  def.obstacles.push_back(geom::MakeRectangle(geom::Vec2{3.55, 2.2}, 0.1, 0.8));
  PlannerConfig config;
  config.transit.max_iterations = 2000;
  const SurveyPlanner planner(std::make_shared<const PondSnapshot>(def), config);
  std::vector<AgentSpec> agents = test::DefaultAgents(2);
  agents[1].start = {3.2, 2.2, 0.0};  // inside the box
  const SurveyPlan plan = planner.Plan(MakeDefaultSurveyDef(), agents);
  EXPECT_EQ(plan.agents[1].status, PlanStatus::kNoSolution);
  EXPECT_EQ(plan.agents[1].lane_count, 0u);
  EXPECT_FALSE(plan.agents[1].skipped_lane_ids.empty());
  EXPECT_EQ(plan.status, PlanStatus::kNoSolution);
  agents[1].start = {2.0, 1.5, 0.0};  // inside an obstacle
  EXPECT_EQ(planner.Plan(MakeDefaultSurveyDef(), agents).agents[1].status,
            PlanStatus::kInvalidStart);
}

TEST(SurveyPlanner, RejectsRepeatedAgentIds) {
  const SurveyPlanner planner(std::make_shared<const PondSnapshot>(MakeDefaultPondDef()),
                              PlannerConfig{});
  std::vector<AgentSpec> agents = test::DefaultAgents(2);
  agents[1].id = agents[0].id;
  EXPECT_THROW(planner.Plan(MakeDefaultSurveyDef(), agents), std::invalid_argument);
}

}  // namespace
}  // namespace swima::planner

namespace swima::planner {
namespace {

TEST(SurveyPlanner, AgentsPlannedOnTwoThreadsMatchTheSequentialPlan) {
  PlannerConfig config;
  config.seed = 3;
  const SurveyPlanner planner(std::make_shared<const PondSnapshot>(MakeDefaultPondDef()), config);
  SurveyDef survey = MakeDefaultSurveyDef();
  survey.retrieval = Pose2{0.3, 1.5, std::numbers::pi};
  const auto agents = test::DefaultAgents(8);
  const SurveyPlan plan = planner.Plan(survey, agents);
  // the same agents again, odd and even ones on two threads at once, in reverse order
  std::vector<AgentPlan> again(agents.size());
  auto work = [&](std::size_t parity) {
    for (std::size_t k = agents.size(); k-- > 0;) {
      if (k % 2 != parity) continue;
      std::vector<LaneSegment> mine;
      for (const LaneSegment& l : plan.lanes) {
        if (l.agent_id == agents[k].id) mine.push_back(l);
      }
      again[k] = planner.PlanAgent(agents[k], mine, plan.allocation.along, survey.retrieval);
    }
  };
  std::thread a(work, 0);
  std::thread b(work, 1);
  a.join();
  b.join();
  for (std::size_t k = 0; k < agents.size(); ++k) {
    ASSERT_EQ(again[k].path.size(), plan.agents[k].path.size()) << "agent " << k;
    for (std::size_t i = 0; i < again[k].path.size(); ++i) {
      ASSERT_EQ(again[k].path[i].x_m, plan.agents[k].path[i].x_m);
      ASSERT_EQ(again[k].path[i].y_m, plan.agents[k].path[i].y_m);
    }
  }
}

}  // namespace
}  // namespace swima::planner
