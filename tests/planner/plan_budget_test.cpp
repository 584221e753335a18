// The planner's time limit and progress count (src/plan_budget.h): a plan past its limit ends
// with an error naming it, progress arrives while planning, and neither changes a path.
#include <gtest/gtest.h>

#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "planner_test_util.h"
#include "swima/planner/survey_planner.h"

namespace swima::planner {
using geom::Pose2;

namespace {

SurveyPlan PlanDefault(const PlannerConfig& config) {
  const SurveyPlanner planner(std::make_shared<const PondSnapshot>(MakeDefaultPondDef()), config);
  SurveyDef survey = MakeDefaultSurveyDef();
  survey.retrieval = Pose2{0.3, 1.5, std::numbers::pi};
  return planner.Plan(survey, test::DefaultAgents(8));
}

// issue #17 item 2: a survey that plans for minutes gave no output and no end.
TEST(PlanBudget, PlanPastItsTimeLimitEndsWithAnErrorNamingTheLimit) {
  for (unsigned threads : {1u, 2u}) {
    PlannerConfig config;
    config.threads = threads;
    config.time_limit_s = 1e-9;  // any work takes longer
    try {
      (void)PlanDefault(config);
      ADD_FAILURE() << "planned within 1 ns on " << threads << " threads";
    } catch (const PlanTimeLimitExceeded& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("planning exceeded its time limit of 1e-09 s "
                          "(survey.plan_time_limit_s)"),
                std::string::npos)
          << what;
      EXPECT_EQ(e.limit_s(), 1e-9);
      EXPECT_EQ(e.progress().agents_total, 8u);
      EXPECT_LT(e.progress().agents_done, 8u);
      EXPECT_GT(e.progress().elapsed_s, 1e-9);
    }
  }
}

TEST(PlanBudget, ProgressCountsEveryAgentAndLane) {
  PlannerConfig config;
  config.progress_period_s = 0.0;  // at every check
  std::vector<PlanProgress> calls;
  config.on_progress = [&](const PlanProgress& p) { calls.push_back(p); };
  const SurveyPlan plan = PlanDefault(config);
  ASSERT_FALSE(calls.empty());
  for (std::size_t i = 1; i < calls.size(); ++i) {
    EXPECT_GE(calls[i].lanes_done, calls[i - 1].lanes_done);
    EXPECT_GE(calls[i].agents_done, calls[i - 1].agents_done);
    EXPECT_GE(calls[i].elapsed_s, calls[i - 1].elapsed_s);
  }
  EXPECT_EQ(calls.back().agents_done, 8u);
  EXPECT_EQ(calls.back().agents_total, 8u);
  EXPECT_EQ(calls.back().lanes_done, plan.lanes.size());
  EXPECT_EQ(calls.back().lanes_total, plan.lanes.size());
}

TEST(PlanBudget, ALimitNotReachedAndProgressChangeNoPath) {
  const SurveyPlan plain = PlanDefault(PlannerConfig{});
  PlannerConfig config;
  config.time_limit_s = 3600.0;
  config.progress_period_s = 0.0;
  config.on_progress = [](const PlanProgress&) {};
  const SurveyPlan limited = PlanDefault(config);
  ASSERT_EQ(limited.agents.size(), plain.agents.size());
  for (std::size_t k = 0; k < plain.agents.size(); ++k) {
    ASSERT_EQ(limited.agents[k].path.size(), plain.agents[k].path.size()) << k;
    for (std::size_t i = 0; i < plain.agents[k].path.size(); ++i) {
      ASSERT_EQ(limited.agents[k].path[i].x_m, plain.agents[k].path[i].x_m);
      ASSERT_EQ(limited.agents[k].path[i].y_m, plain.agents[k].path[i].y_m);
    }
  }
}

}  // namespace
}  // namespace swima::planner
