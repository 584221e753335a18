// The survey as the server runs it (mission_server/survey.h), against perfect poses: each agent
// swims exactly where it is told, at the planner's assumed speed.
#include "mission_server/survey.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "mission/load_mission.h"
#include "mission/placement.h"

namespace swima::server {
namespace {

// single_agent.yaml's tank and region, without adaptive sampling: a lawnmower then home
mission::Mission SmallPond(int agents) {
  return mission::ParseMission(R"(
name: survey_test
seed: 7
pond:
  boundary: [[0, 0], [1, 0], [1, 0.6], [0, 0.6]]
agents:
  count: )" + std::to_string(agents) +
                                   R"(
  placement: {rule: line, from: [0.15, 0.3], to: [0.85, 0.3], heading_deg: 0}
survey:
  region: {rectangle: {min: [0.1, 0.1], max: [0.9, 0.5]}}
  swath_m: 0.12
  retrieval_point: [0.15, 0.3]
  adaptive: false
)",
                               "survey_test.yaml");
}

constexpr double kDtS = 0.5;        // one control step
constexpr double kSpeedMS = 0.028;  // the planner's assumed speed (survey.cpp)
// What the lanes of this region cover with perfect poses: 7/9 of its coverage cells (0.778
// measured; the lane ends inside the turns stay unswept). Well below it, lanes were skipped.
constexpr double kLawnmowerCoverage = 0.75;
// Guidance declares a path finished about a lookahead (0.24 m) before its last point; the
// agent stops within this of the retrieval point (0.157 m measured).
constexpr double kHomeM = 0.2;

struct Pond {
  std::vector<SurveyAgentInput> agents;
  double t_s = 0;
  std::vector<SurveyCommand> last;
};

Pond StartPond(const std::vector<mission::StartPose>& starts) {
  Pond p;
  for (const auto& s : starts) {
    SurveyAgentInput a;
    a.have_pose = true;
    a.x_m = s.position_m.x;
    a.y_m = s.position_m.y;
    a.psi_rad = s.heading_rad;
    p.agents.push_back(a);
  }
  return p;
}

// One step: the survey decides, each active agent turns to its heading at once and swims.
void StepPond(Survey& survey, Pond& p) {
  p.last = survey.Step(p.t_s, p.agents);
  for (size_t i = 0; i < p.agents.size(); ++i) {
    if (!p.last[i].active) continue;
    SurveyAgentInput& a = p.agents[i];
    a.psi_rad = p.last[i].heading_rad;
    a.x_m += kSpeedMS * kDtS * std::cos(a.psi_rad);
    a.y_m += kSpeedMS * kDtS * std::sin(a.psi_rad);
  }
  p.t_s += kDtS;
}

// Steps until every agent is done, at most `max_steps`; returns the steps taken.
int RunUntilDone(Survey& survey, Pond& p, int max_steps) {
  int steps = 0;
  while (steps < max_steps && !(steps > 0 && survey.AllDone())) {
    StepPond(survey, p);
    ++steps;
  }
  return steps;
}

TEST(Survey, SweepsItsLanesAndComesHomeWithPerfectPoses) {
  const mission::Mission m = SmallPond(1);
  const auto starts = mission::StartPoses(m);
  Survey survey(m, starts);
  ASSERT_EQ(survey.plan().agents.size(), 1u);
  EXPECT_GT(survey.plan().lanes.size(), 2u);
  Pond p = StartPond(starts);
  const int steps = RunUntilDone(survey, p, 4000);
  EXPECT_LT(steps, 4000) << "the survey never finished";
  EXPECT_TRUE(survey.AllDone());
  EXPECT_GE(survey.CoverageFraction(), kLawnmowerCoverage);
  // the lawnmower ends at the retrieval point
  EXPECT_LT(std::hypot(p.agents[0].x_m - 0.15, p.agents[0].y_m - 0.3), kHomeM);
  const auto report = survey.Report();
  EXPECT_EQ(report["agents_recalled"], 0);
  EXPECT_EQ(report["agents_lost"], 0);
  EXPECT_EQ(report["replans"], 0);
}

TEST(Survey, RecallsAnAgentOnLowCharge) {
  const mission::Mission m = SmallPond(1);
  const auto starts = mission::StartPoses(m);
  Survey survey(m, starts);
  Pond p = StartPond(starts);
  for (int k = 0; k < 60; ++k) StepPond(survey, p);  // 30 s: on the first lanes
  const double coverage_before = survey.CoverageFraction();
  EXPECT_EQ(survey.Report()["agents_recalled"], 0);
  // 0.05 above the brown-out charge (0.5, the prior's): the measured range, less the reserve,
  // is below the way home
  p.agents[0].soc = 0.55;
  RunUntilDone(survey, p, 4000);
  EXPECT_EQ(survey.Report()["agents_recalled"], 1);
  EXPECT_TRUE(survey.AllDone());
  EXPECT_FALSE(survey.Complete());  // it went home instead of finishing its lanes
  EXPECT_LT(survey.CoverageFraction(), kLawnmowerCoverage);
  EXPECT_GE(survey.CoverageFraction(), coverage_before);
  EXPECT_LT(std::hypot(p.agents[0].x_m - 0.15, p.agents[0].y_m - 0.3), kHomeM);  // home
  EXPECT_FALSE(p.last[0].active);
}

TEST(Survey, ReplansWhenAnAgentIsLost) {
  const mission::Mission m = SmallPond(2);
  const auto starts = mission::StartPoses(m);
  Survey survey(m, starts);
  Pond p = StartPond(starts);
  for (int k = 0; k < 20; ++k) StepPond(survey, p);
  p.agents[1].lost = true;
  StepPond(survey, p);
  const auto report = survey.Report();
  EXPECT_EQ(report["agents_lost"], 1);
  EXPECT_EQ(report["replans"], 1);
  EXPECT_FALSE(p.last[1].active);  // a lost agent gets no command
  EXPECT_TRUE(p.last[0].active);   // the other takes its lanes
  RunUntilDone(survey, p, 6000);
  EXPECT_TRUE(survey.AllDone());
  EXPECT_GE(survey.CoverageFraction(), kLawnmowerCoverage);
}

}  // namespace
}  // namespace swima::server
