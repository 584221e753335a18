// The server's online energy estimate (mission_server/energy_estimator.h), fed what the real
// agent models publish: a Swima of the Table I firmware, the 14 mAh cell and the LDO power
// path swims circles in a Box2D tank through the swarm's coupling (coupled_swimmer.h).
#include "mission_server/energy_estimator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "coupled_swimmer.h"

namespace swima::server {
namespace {

// The tank, one agent, the mission's cell `capacity_mah` (the agent's and, unless told
// otherwise, the prior's).
mission::Mission Tank(double capacity_mah) {
  return testing::OneSwimaTank(capacity_mah, 1.25, 0.75, "");
}

struct Swim {
  std::vector<SurveyAgentInput> samples;  // one per 0.1 s step, as the server sees them
  std::vector<double> t_s;
  double first_brownout_s = -1;  // the model's true endurance
  double distance_m = 0;         // ground covered until then
};

// Circles until the first brown-out (the cell's counter), at most max_s.
Swim SwimToBrownout(const mission::Mission& m, double max_s) {
  testing::CoupledSwimmers pond(m);
  Swim s;
  world::BodyState last = pond.body(0);
  while (pond.t_s() < max_s) {
    pond.Step({testing::CircleCommand(pond.body(0), {1.25, 1.25})});
    s.samples.push_back(pond.Inputs()[0]);
    s.t_s.push_back(pond.t_s());
    const world::BodyState b = pond.body(0);
    s.distance_m += std::hypot(b.x_m - last.x_m, b.y_m - last.y_m);
    last = b;
    if (pond.agent(0).counters.brownouts > 0) {
      s.first_brownout_s = pond.t_s();
      break;
    }
  }
  return s;
}

// The estimate after the samples up to t_s (every step commanded to swim).
EnergyEstimate EstimateUntil(const Swim& s, double t_s) {
  EnergyEstimate e;
  for (size_t k = 0; k < s.samples.size() && s.t_s[k] <= t_s + 1e-9; ++k) {
    const SurveyAgentInput& a = s.samples[k];
    EnergyObservePose(e, s.t_s[k], a.x_m, a.y_m, a.psi_rad, k > 0);
    EnergyObserveTelemetry(e, s.t_s[k], a.soc, a.health, a.brownouts, k > 0);
  }
  return e;
}

TEST(EnergyEstimator, PriorScalesWithTheMissionsCapacityAndRegulator) {
  const EnergyPrior p14 = EnergyPriorOf(Tank(14));
  const EnergyPrior p28 = EnergyPriorOf(Tank(28));
  EXPECT_NEAR(p28.discharge_soc_per_s, p14.discharge_soc_per_s / 2, 1e-12);
  EXPECT_DOUBLE_EQ(p14.brownout_soc, 0.5);  // the paper's half charge left (Sec. III-C)
  mission::Mission ideal = Tank(14);
  ideal.agents.ideal_regulator = true;
  EXPECT_LT(EnergyPriorOf(ideal).brownout_soc, 0.1);
  // a fresh estimate is the prior: 515 s of closed-loop swimming at 28 mm/s for 14 mAh
  const EnergyPrediction fresh = EnergyPredict(p14, EnergyEstimate{});
  EXPECT_NEAR(fresh.time_to_brownout_s, 515.0, 1e-6);
  EXPECT_NEAR(fresh.range_m, 515.0 * 0.028, 1e-6);
}

// Issue #14: the estimate converges to the model's true endurance within 10 % in 60 s of
// swimming, from the right prior and from one whose capacity is off by 30 % either way.
TEST(EnergyEstimator, ConvergesToTheModelsEnduranceIn60sOfSwimming) {
  const Swim s = SwimToBrownout(Tank(14), 1500);
  ASSERT_GT(s.first_brownout_s, 300.0) << "no brown-out in the closed-loop run";
  const double true_speed_m_s = s.distance_m / s.first_brownout_s;
  for (const double prior_mah : {14.0, 14.0 * 0.7, 14.0 * 1.3}) {
    const EnergyPrior prior = EnergyPriorOf(Tank(prior_mah));
    const EnergyEstimate e = EstimateUntil(s, 60.0);
    const EnergyPrediction p = EnergyPredict(prior, e);
    const double predicted_s = 60.0 + p.time_to_brownout_s;
    EXPECT_NEAR(predicted_s, s.first_brownout_s, 0.1 * s.first_brownout_s)
        << "prior " << prior_mah << " mAh";
    EXPECT_NEAR(p.speed_m_s, true_speed_m_s, 0.1 * true_speed_m_s) << "prior " << prior_mah;
    EXPECT_NEAR(p.range_m + 60.0 * p.speed_m_s, s.distance_m, 0.15 * s.distance_m)
        << "prior " << prior_mah;
    EXPECT_GT(p.turn_rate_rad_s, 0.0);                  // circles: it turns all the time
    EXPECT_LT(p.relative_std, prior.relative_std / 2);  // the prior's weight has fallen
  }
  // the prior alone (no swimming yet) is off by the 30 % it was given
  const EnergyPrediction wrong = EnergyPredict(EnergyPriorOf(Tank(14 * 1.3)), EnergyEstimate{});
  EXPECT_GT(wrong.time_to_brownout_s, 1.2 * s.first_brownout_s);
}

TEST(EnergyEstimator, ABrownOutOnlyTheCounterShowsIsSeen) {
  EnergyEstimate e;
  EnergyObserveTelemetry(e, 0.1, 0.9, AgentHealth::kRunning, 0, true);
  EXPECT_FALSE(e.browned_out);
  // the reset lasted less than a telemetry period: the agent is booting again, counter 1
  EnergyObserveTelemetry(e, 0.2, 0.6, AgentHealth::kBooting, 1, true);
  EXPECT_TRUE(e.browned_out);
  EXPECT_DOUBLE_EQ(e.brownout_soc, 0.6);
  EXPECT_DOUBLE_EQ(e.soc_used, 0.0);  // not running: no discharge evidence from that step
}

}  // namespace
}  // namespace swima::server
