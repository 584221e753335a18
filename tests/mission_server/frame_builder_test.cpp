// The server's scene for the renderer (mission_server/frame_builder.h).
#include "mission_server/frame_builder.h"

#include <gtest/gtest.h>

#include <vector>

#include "mission/load_mission.h"

namespace swima::server {
namespace {

mission::Mission SmallPond() {
  return mission::ParseMission(R"(
name: frames
pond:
  boundary: [[0, 0], [2, 0], [2, 1], [0, 1]]
  obstacles:
    - [[0.9, 0.4], [1.1, 0.4], [1.1, 0.6], [0.9, 0.6]]
agents:
  count: 3
  placement: {rule: line, from: [0.3, 0.2], to: [1.7, 0.2], heading_deg: 90}
)",
                               "frames.yaml");
}

TEST(PushTrail, KeepsTheNewestPointsOfASeenAgent) {
  AgentDisplay a;
  PushTrail(a, 3);
  EXPECT_TRUE(a.trail.empty());  // not seen yet: nothing to draw
  a.seen = true;
  for (int i = 0; i < 5; ++i) {
    a.x_m = i;
    PushTrail(a, 3);
  }
  ASSERT_EQ(a.trail.size(), 3u);
  EXPECT_DOUBLE_EQ(a.trail.front().x, 2.0);
  EXPECT_DOUBLE_EQ(a.trail.back().x, 4.0);
}

TEST(BuildScene, DrawsThePondAndOnlyTheAgentsSeen) {
  const mission::Mission m = SmallPond();
  std::vector<AgentDisplay> agents(3);
  agents[0].seen = true;
  agents[0].x_m = 0.5;
  agents[0].y_m = 0.25;
  agents[0].psi_rad = 1.0;
  agents[0].soc = 0.7;
  agents[0].firmware_state = AgentHealth::kRunning;
  agents[0].trail = {{0.4, 0.2}, {0.5, 0.25}};
  agents[2].seen = true;
  agents[2].firmware_state = AgentHealth::kOff;  // (a wire value past 4 reads as off at ingest)
  const render::Scene s = BuildScene(m, agents, 12.5, "title", {render::PlannedPath{1, {{0, 0}}}},
                                     {geom::Segment{{0, 0}, {1, 1}}});
  EXPECT_EQ(s.pond.size(), m.pond.boundary.size());
  ASSERT_EQ(s.obstacles.size(), 1u);
  EXPECT_EQ(s.obstacles[0].size(), 4u);
  ASSERT_EQ(s.agents.size(), 2u);
  EXPECT_EQ(s.agents[0].id, 0u);
  EXPECT_DOUBLE_EQ(s.agents[0].x_m, 0.5);
  EXPECT_DOUBLE_EQ(s.agents[0].psi_rad, 1.0);
  EXPECT_DOUBLE_EQ(s.agents[0].battery_soc, 0.7);
  EXPECT_EQ(s.agents[0].firmware_state, AgentHealth::kRunning);
  ASSERT_EQ(s.agents[0].trail.size(), 2u);
  EXPECT_DOUBLE_EQ(s.agents[0].trail[1].y, 0.25);
  EXPECT_EQ(s.agents[1].id, 2u);
  EXPECT_EQ(s.agents[1].firmware_state, AgentHealth::kOff);
  EXPECT_EQ(s.paths.size(), 1u);
  EXPECT_EQ(s.lanes.size(), 1u);
  EXPECT_DOUBLE_EQ(s.time_s, 12.5);
  EXPECT_EQ(s.title, "title");
}

}  // namespace
}  // namespace swima::server
