// The server's inputs (mission_server/inputs.h): which agents it never located.
#include "mission_server/inputs.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <vector>

namespace swima::server {
namespace {

dds::TrackerPose Pose(uint32_t agent_id, double x_m) {
  dds::TrackerPose p{};
  p.agent_id = agent_id;
  p.seq = 1;
  p.stamp_s = 0.1;
  p.x_m = x_m;
  p.y_m = 0.5;
  p.psi_rad = 0.0;
  return p;
}

// issue #17 item 5: a run went on with no pose of an agent ever arriving, and nothing said so.
TEST(AgentsNeverLocated, AreTheAgentsWithoutAnAcceptedPose) {
  std::vector<AgentView> agents(4);
  EXPECT_EQ(AgentsNeverLocated(agents), (std::vector<uint32_t>{0, 1, 2, 3}));
  ASSERT_EQ(ApplyPose(Pose(0, 1.0), agents), InputVerdict::kApplied);
  ASSERT_EQ(ApplyPose(Pose(2, 1.0), agents), InputVerdict::kApplied);
  // a rejected pose locates nothing
  ASSERT_EQ(ApplyPose(Pose(3, std::numeric_limits<double>::quiet_NaN()), agents),
            InputVerdict::kRejected);
  EXPECT_EQ(AgentsNeverLocated(agents), (std::vector<uint32_t>{1, 3}));
  ASSERT_EQ(ApplyPose(Pose(1, 1.0), agents), InputVerdict::kApplied);
  ASSERT_EQ(ApplyPose(Pose(3, 1.0), agents), InputVerdict::kApplied);
  EXPECT_TRUE(AgentsNeverLocated(agents).empty());
}

}  // namespace
}  // namespace swima::server
