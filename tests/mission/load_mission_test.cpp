// The shipped missions load, with the values their comments promise.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "mission/load_mission.h"
#include "mission/placement.h"

namespace swima::mission {
namespace {

const std::filesystem::path kMissions = SWIMA_MISSIONS_DIR;

TEST(LoadMission, EveryShippedMissionLoads) {
  int loaded = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kMissions)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    Mission m;
    ASSERT_NO_THROW(m = LoadMission(entry.path()));
    EXPECT_FALSE(m.name.empty());
    EXPECT_TRUE(geom::IsCounterClockwise(m.pond.boundary));
    EXPECT_TRUE(geom::IsSimple(m.pond.boundary));
    EXPECT_TRUE(geom::PolygonWithin(m.survey.region, m.pond.boundary));
    EXPECT_EQ(StartPoses(m).size(), m.agents.count);
    ++loaded;
  }
  EXPECT_GE(loaded, 4);
}

TEST(LoadMission, PondSurveyHasTheDocumentedValues) {
  const Mission m = LoadMission(kMissions / "pond_survey.yaml");
  EXPECT_EQ(m.name, "pond_survey");
  EXPECT_EQ(m.seed, 1u);
  EXPECT_EQ(m.source_file, kMissions / "pond_survey.yaml");
  EXPECT_EQ(m.clock.mode, ClockMode::kLockstep);
  EXPECT_FALSE(m.clock.physics_dt_s.has_value());

  const geom::Box box = geom::BoundingBox(m.pond.boundary);
  EXPECT_NEAR(box.max.x - box.min.x, 2.4, 1e-12);
  EXPECT_NEAR(box.max.y - box.min.y, 1.6, 1e-12);
  ASSERT_EQ(m.pond.obstacles.size(), 1u);
  EXPECT_EQ(m.pond.obstacles[0].name, "rock");
  EXPECT_TRUE(geom::IsCounterClockwise(m.pond.obstacles[0].polygon));
  ASSERT_TRUE(m.pond.start_area.has_value());
  EXPECT_NEAR(m.pond.tracker.heading_noise_rad, std::numbers::pi / 180.0, 1e-12);

  EXPECT_EQ(m.agents.count, 8u);
  EXPECT_EQ(m.agents.placement.rule, PlacementRule::kGrid);
  EXPECT_DOUBLE_EQ(m.agents.placement.clearance_m, 0.05);
  EXPECT_DOUBLE_EQ(m.agents.placement.min_spacing_m, 0.06);
  EXPECT_DOUBLE_EQ(m.agents.battery_capacity_mah, 14.0);
  EXPECT_FALSE(m.agents.firmware.c_p.has_value());  // the firmware block is all comments

  EXPECT_EQ(m.pollution.model, PollutionModel::kPlume);
  ASSERT_EQ(m.pollution.sources.size(), 2u);
  EXPECT_EQ(m.pollution.sources[0].name, "outfall");
  EXPECT_TRUE(std::isinf(m.pollution.sources[0].stop_s));

  // the default region: the pond inset by 0.1 m; the survey must be feasible for 8 agents.
  const double region_m2 = geom::Area(m.survey.region);
  EXPECT_NEAR(region_m2, 2.2 * 1.4 - (4.0 - std::numbers::pi) * 0.2 * 0.2, 0.01);
  const double lanes_m = (region_m2 - geom::Area(m.pond.obstacles[0].polygon)) / m.survey.swath_m;
  EXPECT_GT(lanes_m, 20.0);
  EXPECT_LT(lanes_m, 30.0);
  const double travel_budget_m = 8 * 0.0224 * 18 * 60 * (1.0 - m.survey.reserve_fraction);
  EXPECT_GT(travel_budget_m, 4.0 * lanes_m);
  for (const geom::Vec2& p : m.survey.region) {
    EXPECT_GE(geom::DistanceToBoundary(p, m.pond.boundary), 0.1 - 1e-9);
  }
  ASSERT_TRUE(m.survey.retrieval_point_m.has_value());

  EXPECT_DOUBLE_EQ(m.end.max_time_s, 1800.0);
  EXPECT_TRUE(m.end.when_survey_complete);
  EXPECT_EQ(m.outputs.frame_width, 1280);
  EXPECT_TRUE(m.faults.empty());
}

TEST(LoadMission, ScalePondPlacesTenThousandAgents) {
  const Mission file = LoadMission(kMissions / "scale_pond.yaml");
  EXPECT_EQ(file.agents.count, 1000u);
  EXPECT_EQ(file.pollution.model, PollutionModel::kAdvectionDiffusion);
  EXPECT_EQ(file.pond.obstacles.size(), 3u);
  const Mission m = WithAgentCount(file, 10000);
  const std::vector<StartPose> poses = StartPoses(m);
  ASSERT_EQ(poses.size(), 10000u);
  std::vector<geom::Vec2> positions;
  for (const StartPose& p : poses) {
    EXPECT_FALSE(WhyPositionBlocked(m.pond, p.position_m, 0.05).has_value());
    positions.push_back(p.position_m);
  }
  EXPECT_FALSE(FindTooClosePair(positions, 0.06).has_value());
  // about one agent per square metre: nearest neighbours about 1 m apart.
  EXPECT_GT(geom::Distance(positions[0], positions[1]), 0.9);
  EXPECT_LT(geom::Distance(positions[0], positions[1]), 1.1);
}

TEST(LoadMission, FaultDrillParsesEveryKind) {
  const Mission m = LoadMission(kMissions / "fault_drill.yaml");
  EXPECT_EQ(m.clock.mode, ClockMode::kRealtime);
  EXPECT_DOUBLE_EQ(m.clock.realtime_factor, 4.0);
  EXPECT_EQ(m.agents.placement.rule, PlacementRule::kLine);
  EXPECT_EQ(m.pond.obstacles[0].name, "obstacle0");
  EXPECT_TRUE(geom::IsCounterClockwise(m.pond.boundary));  // written clockwise
  ASSERT_EQ(m.faults.size(), 9u);
  EXPECT_EQ(KindOf(m.faults[0]), FaultKind::kKill);
  EXPECT_EQ(m.faults[0].agent, std::optional<std::size_t>(0));
  EXPECT_GT(m.faults[0].mark.line, 0);
  EXPECT_EQ(std::get<WireBurnout>(m.faults[2].effect).tail, 2);
  EXPECT_DOUBLE_EQ(std::get<DdsDelay>(m.faults[7].effect).duration_s, 60.0);
  EXPECT_DOUBLE_EQ(std::get<DdsDelay>(m.faults[7].effect).delay_s, 0.3);
  EXPECT_FALSE(m.faults[5].agent.has_value());
  EXPECT_EQ(KindOf(m.faults[8]), FaultKind::kServerCrash);
  EXPECT_DOUBLE_EQ(std::get<ServerCrash>(m.faults[8].effect).restart_after_s, 5.0);
  EXPECT_TRUE(std::holds_alternative<Kill>(m.faults[0].effect));  // a kill has no arguments
  // defaults are filled: a firmware hang without duration lasts forever.
  const Mission hang = ParseMission(R"(
name: h
pond: {boundary: {rectangle: {min: [0, 0], max: [1, 1]}}}
agents: {count: 1, placement: {rule: grid}}
faults: [{kind: firmware_hang, agent: 0, at_s: 3}]
)");
  EXPECT_TRUE(std::isinf(std::get<FirmwareHang>(hang.faults[0].effect).duration_s));
}

// FaultArguments names each kind's fields as the file does, in name order, with the loaded values.
using Args = std::vector<std::pair<std::string, double>>;
Args Named(const Fault& fault) {
  Args out;
  for (const FaultArgument& a : FaultArguments(fault)) out.emplace_back(a.name, a.value);
  return out;
}

TEST(LoadMission, FaultArgumentsNameTheFields) {
  const Mission m = LoadMission(kMissions / "fault_drill.yaml");
  ASSERT_EQ(m.faults.size(), 9u);
  EXPECT_EQ(Named(m.faults[0]), Args{});  // kill
  EXPECT_EQ(Named(m.faults[2]), (Args{{"tail", 2.0}}));
  // the loader's table has duration_s first; the names come back sorted
  EXPECT_EQ(Named(m.faults[7]), (Args{{"delay_s", 0.3}, {"duration_s", 60.0}}));
  EXPECT_EQ(Named(m.faults[8]), (Args{{"restart_after_s", 5.0}}));
}

TEST(LoadMission, SingleAgentUsesExplicitPose) {
  const Mission m = LoadMission(kMissions / "single_agent.yaml");
  EXPECT_EQ(m.agents.count, 1u);
  ASSERT_EQ(m.agents.placement.poses.size(), 1u);
  EXPECT_DOUBLE_EQ(m.agents.placement.poses[0].position_m.x, 0.15);
  EXPECT_DOUBLE_EQ(m.survey.reserve_fraction, 0.2);  // default
  EXPECT_NEAR(geom::Area(m.survey.region), 0.32, 1e-12);
}

TEST(LoadMission, AgentCountOverrideKeepsTheRule) {
  const Mission file = LoadMission(kMissions / "pond_survey.yaml");
  const Mission m = WithAgentCount(file, 20);
  EXPECT_EQ(m.agents.count, 20u);
  EXPECT_EQ(StartPoses(m).size(), 20u);
  EXPECT_EQ(file.agents.count, 8u);  // the original is untouched
  EXPECT_THROW(WithAgentCount(file, 0), MissionError);
  EXPECT_THROW(WithAgentCount(file, kMaxAgents + 1), MissionError);
  try {
    (void)WithAgentCount(file, 5000);
    FAIL() << "5000 agents fit in a 0.3 m x 0.7 m start area?";
  } catch (const MissionError& e) {
    EXPECT_EQ(e.key_path(), "agents.count");
    EXPECT_NE(std::string(e.what()).find("pond_survey.yaml:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cannot place 5000 agents"), std::string::npos);
  }
}

TEST(LoadMission, OverrideIsCheckedAgainstFaults) {
  const Mission file = LoadMission(kMissions / "fault_drill.yaml");
  EXPECT_NO_THROW(WithAgentCount(file, 6));
  try {
    (void)WithAgentCount(file, 3);
    FAIL() << "fault on agent 3 accepted with 3 agents";
  } catch (const MissionError& e) {
    EXPECT_EQ(e.key_path(), "faults[3].agent");
    EXPECT_GT(e.line(), 0);
  }
}

TEST(LoadMission, ParsesUnitsAndDefaults) {
  const Mission m = ParseMission(R"(
name: units
seed: 18446744073709551615
pond:
  boundary: [[0, 0], [0, 2], [3, 2], [3, 0]]   # clockwise
  current_m_s: [0.01, -0.02]
agents:
  count: 3
  placement: {rule: line, from: [0.5, 1], to: [2.5, 1], heading_deg: 90}
  firmware: {c_p: 0.3, t_s: 0.002, f_a_hz: 1}
clock: {physics_dt_s: 0.002}
)",
                                 "inline.yaml");
  EXPECT_EQ(m.seed, 18446744073709551615ull);
  EXPECT_EQ(m.source_file, "inline.yaml");
  EXPECT_TRUE(geom::IsCounterClockwise(m.pond.boundary));
  EXPECT_DOUBLE_EQ(m.pond.current_m_s.y, -0.02);
  EXPECT_NEAR(m.agents.placement.heading_rad, std::numbers::pi / 2, 1e-12);
  EXPECT_DOUBLE_EQ(*m.agents.firmware.c_p, 0.3);
  EXPECT_DOUBLE_EQ(*m.agents.firmware.t_s_s, 0.002);
  EXPECT_FALSE(m.agents.firmware.c_e.has_value());
  EXPECT_DOUBLE_EQ(*m.clock.physics_dt_s, 0.002);
  // defaults for absent sections
  EXPECT_EQ(m.pollution.model, PollutionModel::kPlume);
  EXPECT_TRUE(m.pollution.sources.empty());
  EXPECT_DOUBLE_EQ(m.survey.swath_m, 0.12);
  EXPECT_NEAR(geom::Area(m.survey.region), 2.8 * 1.8, 1e-9);
  EXPECT_DOUBLE_EQ(m.survey.plan_time_limit_s, 300.0);
  EXPECT_DOUBLE_EQ(m.end.max_time_s, 1800.0);
  EXPECT_TRUE(m.outputs.render);
  const auto poses = StartPoses(m);
  ASSERT_EQ(poses.size(), 3u);
  EXPECT_DOUBLE_EQ(poses[1].position_m.x, 1.5);
}

// The lowest rates and the most lanes are accepted (issue #17 items 2 and 5: the bounds are
// floors, not a shift of the range).
TEST(LoadMission, AcceptsTheBoundsThemselves) {
  const Mission m = ParseMission(R"(
name: bounds
pond:
  boundary: [[0, 0], [2, 0], [2, 1], [0, 1]]
  tracker: {rate_hz: 0.1}
agents: {count: 1, placement: {rule: grid}}
clock: {mode: realtime, realtime_factor: 0.001}
pollution: {sensor: {sample_rate_hz: 0.1}}
survey: {margin_m: 0, swath_m: 0.001, plan_time_limit_s: 0.5}
outputs: {screenshot_every_s: 0.1, telemetry_every_s: 0.1, log_checkpoint_every_s: 10}
)");
  EXPECT_DOUBLE_EQ(m.pond.tracker.rate_hz, 0.1);
  EXPECT_DOUBLE_EQ(m.clock.realtime_factor, 0.001);
  EXPECT_DOUBLE_EQ(m.pollution.sensor.sample_rate_hz, 0.1);
  EXPECT_DOUBLE_EQ(m.survey.swath_m, 0.001);  // 2 m / 0.001 m = 2000 lanes, the most
  EXPECT_DOUBLE_EQ(m.survey.plan_time_limit_s, 0.5);
  EXPECT_DOUBLE_EQ(m.outputs.screenshot_every_s, 0.1);
  EXPECT_DOUBLE_EQ(m.outputs.telemetry_every_s, 0.1);
  EXPECT_DOUBLE_EQ(m.outputs.log_checkpoint_every_s, 10);
}

TEST(LoadMission, ToStringNamesMatchTheFileSpelling) {
  EXPECT_EQ(ToString(ClockMode::kRealtime), "realtime");
  EXPECT_EQ(ToString(PlacementRule::kExplicit), "explicit");
  EXPECT_EQ(ToString(PollutionModel::kAdvectionDiffusion), "advection_diffusion");
  EXPECT_EQ(ToString(FaultKind::kWireBurnout), "wire_burnout");
}

}  // namespace
}  // namespace swima::mission
