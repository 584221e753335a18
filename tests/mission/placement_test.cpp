// Placement rules expand into N valid start poses, or fail with a clear message.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "mission/load_mission.h"
#include "mission/placement.h"

namespace swima::mission {
namespace {

const std::filesystem::path kMissions = SWIMA_MISSIONS_DIR;

// every pose valid: inside, clear of walls and obstacles, apart from every other pose.
void ExpectValid(const Mission& m, const std::vector<StartPose>& poses) {
  const Placement& p = m.agents.placement;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const auto why = WhyPositionBlocked(m.pond, poses[i].position_m, p.clearance_m);
    EXPECT_FALSE(why.has_value()) << "pose " << i << ": " << why.value_or("");
    for (std::size_t j = i + 1; j < poses.size(); ++j) {
      ASSERT_GE(geom::Distance(poses[i].position_m, poses[j].position_m), p.min_spacing_m)
          << "poses " << i << " and " << j;
    }
  }
}

TEST(Placement, GridFillsTheStartAreaForManyCounts) {
  const Mission m = LoadMission(kMissions / "pond_survey.yaml");
  const geom::Polygon& area = *m.pond.start_area;
  for (std::size_t n : {1u, 2u, 7u, 8u, 9u, 20u, 33u, 50u}) {
    SCOPED_TRACE(n);
    const auto poses = StartPoses(m, n);
    ASSERT_EQ(poses.size(), n);
    ExpectValid(m, poses);
    for (const StartPose& p : poses) {
      EXPECT_TRUE(geom::PointInOrOnPolygon(p.position_m, area));
      EXPECT_DOUBLE_EQ(p.heading_rad, 0.0);
    }
  }
}

TEST(Placement, GridIsDeterministic) {
  const Mission m = LoadMission(kMissions / "pond_survey.yaml");
  const auto a = StartPoses(m, 20);
  const auto b = StartPoses(m, 20);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].position_m, b[i].position_m);
  }
}

TEST(Placement, GridAtTheLimitAndBeyond) {
  const Mission m = LoadMission(kMissions / "pond_survey.yaml");
  // 0.3 m x 0.7 m at 0.06 m: 6 x 12 = 72 lattice points, all clear of the wall.
  EXPECT_EQ(StartPoses(m, 72).size(), 72u);
  try {
    (void)StartPoses(m, 73);
    FAIL() << "73 agents fit";
  } catch (const MissionError& e) {
    EXPECT_EQ(e.key_path(), "agents.count");
    EXPECT_EQ(e.line(), m.agents.placement.mark.line);
    EXPECT_NE(std::string(e.what()).find("cannot place 73 agents in pond.start_area: at most 72"),
              std::string::npos)
        << e.what();
  }
}

TEST(Placement, GridWithFixedSpacingAvoidsObstacles) {
  const Mission m = ParseMission(R"(
name: spaced
pond:
  boundary: {rectangle: {min: [0, 0], max: [2, 2]}}
  obstacles:
    - {name: rock, shape: {circle: {center: [1, 1], radius_m: 0.3}}}
agents:
  count: 30
  placement: {rule: grid, spacing_m: 0.25, heading_deg: 45}
)");
  const auto poses = StartPoses(m, 30);
  ASSERT_EQ(poses.size(), 30u);
  ExpectValid(m, poses);
  EXPECT_NEAR(poses[1].position_m.x - poses[0].position_m.x, 0.25, 1e-12);
  EXPECT_NEAR(poses[0].heading_rad, std::numbers::pi / 4, 1e-12);
  // the pond at 0.25 m: 9 x 9 lattice points, the outer ring on the walls, and the 5 points
  // within 0.35 m of the rock's centre blocked: 7 x 7 - 5 = 44.
  const auto all = ExpandPlacement(m.pond, m.agents.placement, 44);
  ExpectValid(m, all);
  EXPECT_THROW(ExpandPlacement(m.pond, m.agents.placement, 45), std::invalid_argument);
}

TEST(Placement, GridInAConcavePondSkipsTheNotch) {
  const Mission m = ParseMission(R"(
name: u_pond
pond:
  boundary: [[0, 0], [3, 0], [3, 3], [2, 3], [2, 1], [1, 1], [1, 3], [0, 3]]
agents:
  count: 100
  placement: {rule: grid}
)");
  const auto poses = StartPoses(m);
  ASSERT_EQ(poses.size(), 100u);
  ExpectValid(m, poses);
}

TEST(Placement, LineIsEvenWithBothEnds) {
  const Mission m = LoadMission(kMissions / "fault_drill.yaml");
  const auto poses = StartPoses(m, 6);
  ASSERT_EQ(poses.size(), 6u);
  ExpectValid(m, poses);
  EXPECT_EQ(poses.front().position_m, m.agents.placement.line_from_m);
  EXPECT_EQ(poses.back().position_m, m.agents.placement.line_to_m);
  const double gap = geom::Distance(poses[0].position_m, poses[1].position_m);
  for (std::size_t i = 1; i + 1 < poses.size(); ++i) {
    EXPECT_NEAR(geom::Distance(poses[i].position_m, poses[i + 1].position_m), gap, 1e-12);
  }
  const auto one = StartPoses(m, 1);  // a single agent at the middle
  EXPECT_NEAR(one[0].position_m.x, 0.5, 1e-12);
  EXPECT_NEAR(one[0].position_m.y, 0.8, 1e-12);
  // the line is ~0.82 m long: 14 agents fit 0.06 m apart, 15 do not.
  EXPECT_EQ(StartPoses(m, 14).size(), 14u);
  try {
    (void)StartPoses(m, 15);
    FAIL() << "15 agents fit on the line";
  } catch (const MissionError& e) {
    EXPECT_NE(std::string(e.what()).find("at most 14 fit 0.06 m apart"), std::string::npos)
        << e.what();
  }
}

TEST(Placement, LineCrossingAnObstacleFails) {
  const Mission m = ParseMission(R"(
name: blocked_line
pond:
  boundary: {rectangle: {min: [0, 0], max: [2, 1]}}
  obstacles: [{name: log, shape: {rectangle: {min: [0.9, 0.3], max: [1.1, 0.7]}}}]
agents:
  count: 2
  placement: {rule: line, from: [0.2, 0.5], to: [1.8, 0.5]}
)");
  EXPECT_EQ(StartPoses(m, 2).size(), 2u);
  try {
    (void)StartPoses(m, 3);  // the middle agent lands on the log
    FAIL() << "an agent was placed inside the log";
  } catch (const MissionError& e) {
    EXPECT_NE(std::string(e.what()).find("inside obstacle 'log'"), std::string::npos) << e.what();
  }
}

TEST(Placement, ExplicitTakesTheFirstN) {
  const Mission m = ParseMission(R"(
name: explicit
pond:
  boundary: {rectangle: {min: [0, 0], max: [2, 1]}}
agents:
  placement:
    rule: explicit
    heading_deg: 90
    poses: [[0.3, 0.5, 0], [0.6, 0.5], [0.9, 0.5, 180]]
)");
  EXPECT_EQ(m.agents.count, 3u);
  const auto poses = StartPoses(m);
  ASSERT_EQ(poses.size(), 3u);
  EXPECT_NEAR(poses[1].heading_rad, std::numbers::pi / 2, 1e-12);  // the placement's heading
  EXPECT_NEAR(poses[2].heading_rad, std::numbers::pi, 1e-12);
  EXPECT_EQ(StartPoses(m, 2).size(), 2u);
  EXPECT_THROW(StartPoses(m, 4), MissionError);
  EXPECT_EQ(WithAgentCount(m, 1).agents.count, 1u);
}

TEST(Placement, FindTooClosePairMatchesBruteForce) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> coord(0.0, 3.0);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<geom::Vec2> pts(200);
    for (auto& p : pts) p = {coord(rng), coord(rng)};
    std::optional<std::pair<std::size_t, std::size_t>> brute;
    for (std::size_t j = 0; j < pts.size() && !brute; ++j) {
      for (std::size_t i = 0; i < j; ++i) {
        if (geom::Distance(pts[i], pts[j]) < 0.06) {
          brute = std::make_pair(i, j);
          break;
        }
      }
    }
    EXPECT_EQ(FindTooClosePair(pts, 0.06), brute) << "trial " << trial;
  }
}

TEST(Placement, WhyPositionBlockedExplains) {
  const Mission m = LoadMission(kMissions / "pond_survey.yaml");
  EXPECT_EQ(WhyPositionBlocked(m.pond, {5, 5}, 0.05), "outside the pond");
  EXPECT_EQ(WhyPositionBlocked(m.pond, {1.25, 0.85}, 0.05), "inside obstacle 'rock'");
  const auto near_wall = WhyPositionBlocked(m.pond, {0.02, 0.8}, 0.05);
  ASSERT_TRUE(near_wall.has_value());
  EXPECT_EQ(*near_wall, "only 0.02 m from the pond wall (clearance_m 0.05)");
  EXPECT_FALSE(WhyPositionBlocked(m.pond, {0.3, 0.8}, 0.05).has_value());
}

}  // namespace
}  // namespace swima::mission
