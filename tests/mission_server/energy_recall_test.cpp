// The survey's recall on the measured energy (mission_server/energy_recall.cpp) and its stop of
// an agent that browned out, with a real Swima (firmware, battery, power path, tails) in the
// Box2D pond through the server's own inputs (coupled_swimmer.h).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "coupled_swimmer.h"
#include "mission/placement.h"
#include "mission_server/survey.h"

namespace swima::server {
namespace {

// One agent, a region far larger than one cell swims (about 38 m of lanes against ~15 m of
// range): the energy, not the lanes, ends its survey.
mission::Mission BigRegion(double capacity_mah) {
  return testing::OneSwimaTank(capacity_mah, 0.35, 0.35, R"(survey:
  region: {rectangle: {min: [0.2, 0.2], max: [2.3, 2.3]}}
  swath_m: 0.12
  retrieval_point: [0.3, 0.3]
  adaptive: false
)");
}

struct SurveyRun {
  double recall_s = -1;              // the survey recalled the agent on its energy
  double predicted_brownout_s = -1;  // what it predicted then
  double ended_s = -1;               // the agent parked at home
  uint32_t brownouts_at_end = 0;
  double actual_brownout_s = -1;  // the same agent swimming on after its survey, circling
};

// The survey of `prior` (its capacity the server's prior) with an agent of the true mission.
SurveyRun RunWithPrior(const mission::Mission& truth, const mission::Mission& prior) {
  testing::CoupledSwimmers pond(truth);
  Survey survey(prior, mission::StartPoses(prior));
  SurveyRun r;
  std::vector<SurveyCommand> cmds(1);
  while (pond.t_s() < 2000 && r.ended_s < 0) {
    pond.Step(cmds);
    cmds = survey.Step(pond.t_s(), pond.Inputs());
    if (r.recall_s < 0) {
      const nlohmann::json rep = survey.Report();
      if (rep["agents_recalled"] == 1) {
        r.recall_s = pond.t_s();
        r.predicted_brownout_s = pond.t_s() + rep["energy"][0]["time_to_brownout_s"].get<double>();
      }
    }
    if (survey.Ended(pond.t_s())) r.ended_s = pond.t_s();
  }
  r.brownouts_at_end = pond.agent(0).counters.brownouts;
  while (pond.t_s() < 4000 && pond.agent(0).counters.brownouts == 0) {
    pond.Step({testing::CircleCommand(pond.body(0), {1.25, 1.25})});
  }
  if (pond.agent(0).counters.brownouts > 0) r.actual_brownout_s = pond.t_s();
  return r;
}

// Issue #14: with a wrong prior (capacity off by 30 % either way) the recall comes before the
// predicted and before the actual brown-out, and the agent parks at home without one.
TEST(EnergyRecall, ComesBeforeTheBrownOutWithAPriorOff30PercentEitherWay) {
  const mission::Mission truth = BigRegion(14);
  for (const double prior_mah : {14.0 * 0.7, 14.0 * 1.3}) {
    const SurveyRun r = RunWithPrior(truth, BigRegion(prior_mah));
    std::printf(
        "prior %.1f mAh: recall %.1f s (predicted brown-out %.1f s), parked %.1f s, "
        "brown-out swimming on %.1f s\n",
        prior_mah, r.recall_s, r.predicted_brownout_s, r.ended_s, r.actual_brownout_s);
    ASSERT_GT(r.recall_s, 0) << "prior " << prior_mah << " mAh: no energy recall";
    ASSERT_GT(r.ended_s, 0) << "prior " << prior_mah << " mAh: never parked";
    EXPECT_EQ(r.brownouts_at_end, 0u) << "prior " << prior_mah << " mAh: browned out";
    ASSERT_GT(r.actual_brownout_s, 0) << "prior " << prior_mah << " mAh";
    EXPECT_LT(r.recall_s, r.predicted_brownout_s) << "prior " << prior_mah;
    EXPECT_LT(r.recall_s, r.actual_brownout_s) << "prior " << prior_mah;
    // the reserve was kept: it swam on for a while after parking before it browned out
    const double swum_after_s = r.actual_brownout_s - r.ended_s;
    EXPECT_GT(swum_after_s, 0.1 * r.actual_brownout_s) << "prior " << prior_mah;
    // and the recall did not waste half the battery
    EXPECT_GT(r.recall_s, 0.5 * r.actual_brownout_s) << "prior " << prior_mah;
  }
}

// Issue #14: an agent that browns out anyway is commanded to stop and counted lost, not sent
// out again into a reset loop, even when its reset is shorter than a telemetry period.
TEST(EnergyRecall, ABrownedOutAgentIsStoppedAndNotSentOutAgain) {
  const mission::Mission m = BigRegion(14);
  testing::CoupledSwimmers pond(m);
  Survey survey(m, mission::StartPoses(m));
  std::vector<SurveyCommand> cmds(1);
  while (pond.t_s() < 30.0) {
    pond.Step(cmds);
    cmds = survey.Step(pond.t_s(), pond.Inputs());
  }
  ASSERT_TRUE(cmds[0].active) << "not swimming before the brown-out";
  // the supply sags below the regulator's dropout for 20 ms (sim/sim_faults.cpp's brown-out)
  pond.agent(0).forced_reset_until_s = pond.agent(0).time_s + 0.02;
  double stopped_at_x = 0, stopped_at_y = 0;
  int active_after = 0;
  for (int k = 0; k < 600; ++k) {
    pond.Step(cmds);
    cmds = survey.Step(pond.t_s(), pond.Inputs());
    if (k >= 1) active_after += cmds[0].active ? 1 : 0;
    if (k == 30) {
      stopped_at_x = pond.body(0).x_m;
      stopped_at_y = pond.body(0).y_m;
    }
  }
  EXPECT_EQ(pond.agent(0).counters.brownouts, 1u);  // one reset, no loop
  EXPECT_EQ(active_after, 0) << "sent out again after its brown-out";
  EXPECT_FALSE(pond.agent(0).fw.enabled) << "the firmware was not told to stop";
  // from 3 s after it, the Swima only drifts: swimming, the 57 s would cover ~1.6 m (28 mm/s)
  EXPECT_LT(std::hypot(pond.body(0).x_m - stopped_at_x, pond.body(0).y_m - stopped_at_y), 0.1);
  const nlohmann::json rep = survey.Report();
  EXPECT_EQ(rep["agents_lost"], 1);
  EXPECT_EQ(rep["agents_lost_ids"][0], 0);
  EXPECT_TRUE(rep["energy"][0]["browned_out"].get<bool>());
  EXPECT_TRUE(survey.AllDone());
}

}  // namespace
}  // namespace swima::server
