// FinalState and AddFinalStates (cli/agent_final_state.h): where each agent ended.
#include "cli/agent_final_state.h"

#include <gtest/gtest.h>

namespace swima::cli {
namespace {

TEST(FinalState, HealthyAgentsAreRetrievedOnlyNearTheirRetrievalPoint) {
  EXPECT_EQ(FinalState("running", 0, false, 0.0, false), "retrieved");
  EXPECT_EQ(FinalState("running", 0, false, kRetrievalRadiusM, false), "retrieved");
  EXPECT_EQ(FinalState("running", 0, false, kRetrievalRadiusM + 0.01, false), "stopped");
  EXPECT_EQ(FinalState("failsafe", 0, false, 3.0, false), "stopped");
}

TEST(FinalState, AnAgentStillSwimmingWhenTheRunEndsIsNotRetrieved) {
  // the run hit its time limit while the agent worked a lane next to its start
  EXPECT_EQ(FinalState("running", 0, false, 0.1, true), "stopped");
}

TEST(FinalState, BrownOutAndLossWinOverWhereTheAgentIs) {
  EXPECT_EQ(FinalState("browned_out", 0, false, 0.0, false), "browned_out");
  EXPECT_EQ(FinalState("browned_out", 0, true, 2.0, false), "browned_out");
  EXPECT_EQ(FinalState("running", 0, true, 0.0, false), "lost");  // the server gave up on it
  EXPECT_EQ(FinalState("off", 0, false, 0.0, false), "lost");     // killed
}

TEST(FinalState, AnAgentStoppedForABrownOutEndsBrownedOut) {
  // it rebooted and sits with its tails off: browned out, not merely lost or stopped
  EXPECT_EQ(FinalState("running", 1, true, 2.0, false), "browned_out");
  EXPECT_EQ(FinalState("failsafe", 3, true, 0.0, false), "browned_out");
  // a brown-out the server did not count (it kept the agent): where it ended
  EXPECT_EQ(FinalState("running", 1, false, 0.1, false), "retrieved");
  EXPECT_EQ(FinalState("running", 1, false, 2.0, false), "stopped");
}

TEST(AddFinalStates, SetsEachAgentAndCountsTheRetrieved) {
  nlohmann::json r = {{"agents",
                       {{{"firmware_state", "running"},
                         {"distance_to_retrieval_m", 0.1},
                         {"swimming_at_end", false}},
                        {{"firmware_state", "running"},
                         {"distance_to_retrieval_m", 0.05},
                         {"swimming_at_end", false}},
                        {{"firmware_state", "running"},
                         {"distance_to_retrieval_m", 1.5},
                         {"swimming_at_end", false}},
                        {{"firmware_state", "browned_out"},
                         {"distance_to_retrieval_m", 0.9},
                         {"swimming_at_end", false}}}},
                      {"survey", {{"agents_lost_ids", nlohmann::json::array({1})}}}};
  AddFinalStates(r);
  EXPECT_EQ(r["agents"][0]["final_state"], "retrieved");
  EXPECT_EQ(r["agents"][1]["final_state"], "lost");
  EXPECT_EQ(r["agents"][2]["final_state"], "stopped");
  EXPECT_EQ(r["agents"][3]["final_state"], "browned_out");
  EXPECT_EQ(r["survey"]["agents_retrieved"], 1);
}

TEST(AddFinalStates, AnAgentWithoutAPositionIsNotRetrieved) {
  nlohmann::json r = {{"agents", {{{"firmware_state", "running"}}}}};
  AddFinalStates(r);
  EXPECT_EQ(r["agents"][0]["final_state"], "stopped");
  EXPECT_EQ(r["survey"]["agents_retrieved"], 0);
}

}  // namespace
}  // namespace swima::cli
