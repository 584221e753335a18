#include "mission_server/inputs.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace swima::server {
namespace {

TEST(Inputs, PoseRepeatsAreDuplicatesAndBadOnesRejected) {
  std::vector<AgentView> agents(2);
  dds::TrackerPose p{};
  p.agent_id = 1;
  p.seq = 5;
  p.x_m = 1.5;
  EXPECT_EQ(ApplyPose(p, agents), InputVerdict::kApplied);
  EXPECT_DOUBLE_EQ(agents[1].x, 1.5);
  p.x_m = 9;  // the same step again (a re-published one): not applied
  EXPECT_EQ(ApplyPose(p, agents), InputVerdict::kDuplicate);
  EXPECT_DOUBLE_EQ(agents[1].x, 1.5);
  p.seq = 6;
  EXPECT_EQ(ApplyPose(p, agents), InputVerdict::kApplied);
  p.seq = 7;
  p.y_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(ApplyPose(p, agents), InputVerdict::kRejected);
  p.y_m = 0;
  p.agent_id = 2;
  EXPECT_EQ(ApplyPose(p, agents), InputVerdict::kRejected);
}

TEST(Inputs, TelemetryStaleKeepsTheNewerStateRepeatIsDuplicate) {
  std::vector<AgentView> agents(1);
  dds::AgentTelemetry t{};
  t.seq = 10;
  t.soc = 0.8;
  EXPECT_EQ(ApplyTelemetry(t, agents), InputVerdict::kApplied);
  EXPECT_EQ(ApplyTelemetry(t, agents), InputVerdict::kDuplicate);
  t.seq = 8;
  t.soc = 0.9;
  EXPECT_EQ(ApplyTelemetry(t, agents), InputVerdict::kStale);
  EXPECT_DOUBLE_EQ(agents[0].soc, 0.8);
  t.seq = 11;
  t.psi_hat_rad = std::numeric_limits<double>::infinity();
  EXPECT_EQ(ApplyTelemetry(t, agents), InputVerdict::kRejected);
}

TEST(Inputs, SampleStoreKeepsEachAgentSeqOnceAndCountsMismatches) {
  SampleStore store(2);
  dds::PollutionSample s{};
  s.agent_id = 1;
  s.seq = 3;
  s.reading = 0.25;
  EXPECT_EQ(store.Add(s), InputVerdict::kApplied);
  EXPECT_EQ(store.Add(s), InputVerdict::kDuplicate);
  s.reading = 0.5;  // the same (agent, seq) with another reading
  EXPECT_EQ(store.Add(s), InputVerdict::kDuplicate);
  s.agent_id = 0;
  EXPECT_EQ(store.Add(s), InputVerdict::kApplied);
  s.agent_id = 5;
  EXPECT_EQ(store.Add(s), InputVerdict::kRejected);
  EXPECT_EQ(store.size(), 2u);
  EXPECT_EQ(store.duplicates(), 2u);
  EXPECT_EQ(store.mismatches(), 1u);
  ASSERT_NE(store.Find(1, 3), nullptr);
  EXPECT_DOUBLE_EQ(store.Find(1, 3)->reading, 0.25);
}

TEST(Inputs, SurveyInputsMarkSilentAgentsLost) {
  std::vector<AgentView> agents(2);
  agents[0].have_pose = agents[0].have_telemetry = true;
  agents[0].telemetry_seq = 100;
  agents[1] = agents[0];
  agents[1].telemetry_seq = 60;  // silent for 4 s at step 100
  const auto in = SurveyInputs(agents, 100);
  EXPECT_TRUE(in[0].have_pose);
  EXPECT_FALSE(in[0].lost);
  EXPECT_TRUE(in[1].lost);
}

}  // namespace
}  // namespace swima::server
