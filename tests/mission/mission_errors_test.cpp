// Broken mission files: each gives a MissionError naming the file, the line (and column)
// and the key path. The files are real files in a temporary directory.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "mission/load_mission.h"

namespace swima::mission {
namespace {

struct BrokenCase {
  std::string name;
  std::string text;
  int line;              // expected 1-based line; 0: no line
  std::string key_path;  // expected key path ("" for file-level problems)
  std::string phrase;    // a phrase the message must contain
};

// line numbers below count from the first line of each text.
const std::string kHead =
    "name: t\n"                                        // 1
    "pond:\n"                                          // 2
    "  boundary: [[0, 0], [2, 0], [2, 1], [0, 1]]\n";  // 3
const std::string kAgents =
    "agents:\n"          // 4
    "  count: 2\n"       // 5
    "  placement:\n"     // 6
    "    rule: grid\n";  // 7

const std::string kRock =
    "  obstacles:\n"                                                    // 4
    "    - name: rock\n"                                                // 5
    "      shape: [[0.8, 0.4], [1.2, 0.4], [1.2, 0.6], [0.8, 0.6]]\n";  // 6

std::vector<BrokenCase> Cases() {
  return {
      {"syntax_error", "name: t\npond:\n  boundary: [[0, 0], [2, 0]\nagents: {}\n", 4, "",
       "YAML syntax error"},
      {"tab_indent_syntax_error", "name: t\npond:\n\tboundary: []\n", 3, "", "YAML syntax error"},
      {"unknown_top_level_key", kHead + kAgents + "outptus: {render: false}\n", 8, "outptus",
       "did you mean 'outputs'?"},
      {"unknown_nested_key", kHead + "agents:\n  count: 2\n  placement:\n    rul: grid\n", 7,
       "agents.placement.rul", "did you mean 'rule'?"},
      {"unknown_key_far_from_any", kHead + kAgents + "survey:\n  zzzzzzzzzz: 1\n", 9,
       "survey.zzzzzzzzzz", "known keys here: region, margin_m"},
      {"duplicate_key", kHead + kAgents + "name: u\n", 8, "name", "duplicate key 'name'"},
      {"wrong_type_count", kHead + "agents:\n  count: eight\n  placement: {rule: grid}\n", 5,
       "agents.count", "expected a whole number, got 'eight'"},
      {"wrong_type_fractional_count", kHead + "agents:\n  count: 2.5\n  placement: {rule: grid}\n",
       5, "agents.count", "expected a whole number, got '2.5'"},
      {"wrong_type_quoted_number", kHead + "agents:\n  count: \"2\"\n  placement: {rule: grid}\n",
       5, "agents.count", "expected a whole number, got '2'"},
      {"wrong_type_boundary", "name: t\npond:\n  boundary: 5\n" + kAgents, 3, "pond.boundary",
       "expected a shape"},
      {"wrong_type_coordinate", "name: t\npond:\n  boundary:\n    - [0, 0]\n    - [2, x]\n", 5,
       "pond.boundary[1][1]", "expected a number, got 'x'"},
      {"wrong_type_bool", kHead + kAgents + "outputs:\n  render: maybe\n", 9, "outputs.render",
       "expected true or false"},
      {"wrong_type_section", kHead + kAgents + "end: 5\n", 8, "end", "expected a mapping"},
      {"unknown_enum_value", kHead + kAgents + "clock:\n  mode: lockstpe\n", 9, "clock.mode",
       "did you mean 'lockstep'?"},
      {"empty_file", "", 0, "", "empty"},
      // yaml-cpp 0.7's LoadAll loops forever on this one (jbeder/yaml-cpp#1040).
      {"stray_comma_at_the_start", "# a mission\n,\n" + kHead + kAgents, 2, "",
       "YAML syntax error: no document could be read"},
      {"comments_only_file", "# nothing here\n\n# at all\n", 0, "", "empty"},
      {"two_documents", kHead + kAgents + "---\nname: again\n", 8, "",
       "more than one YAML document"},
      {"not_a_mapping", "- just\n- a list\n", 1, "", "expected a mapping"},
      {"missing_pond", "name: t\n" + kAgents.substr(0), 1, "pond", "missing required key 'pond'"},
      {"missing_name", "pond:\n  boundary: [[0, 0], [2, 0], [2, 1], [0, 1]]\n" + kAgents, 1, "name",
       "missing required key 'name'"},
      {"missing_rule", kHead + "agents:\n  count: 2\n  placement:\n    spacing_m: 0.1\n", 7,
       "agents.placement.rule", "missing required key 'rule'"},
      {"missing_count", kHead + "agents:\n  placement: {rule: grid}\n", 5, "agents.count",
       "missing required key 'count'"},
      {"self_intersecting_pond",
       "name: t\npond:\n  boundary:\n    - [0, 0]\n    - [2, 1]\n    - [2, 0]\n    - [0, 1]\n" +
           kAgents.substr(0),
       4, "pond.boundary[0]", "crosses itself"},
      {"degenerate_pond", "name: t\npond:\n  boundary: [[0, 0], [1, 1], [2, 2]]\n" + kAgents, 3,
       "pond.boundary", "encloses no area"},
      {"too_few_vertices", "name: t\npond:\n  boundary: [[0, 0], [1, 1]]\n" + kAgents, 3,
       "pond.boundary", "at least 3 vertices"},
      {"obstacle_outside_pond",
       kHead +
           "  obstacles:\n    - name: rock\n      shape: [[1.8, 0.4], [2.5, 0.4], [2.5, 0.6], "
           "[1.8, 0.6]]\n" +
           kAgents,
       5, "pond.obstacles[0]", "obstacle 'rock' is not inside the pond boundary"},
      {"obstacle_self_intersecting",
       kHead +
           "  obstacles:\n    - name: rock\n      shape:\n        - [0.8, 0.4]\n"
           "        - [1.2, 0.6]\n        - [1.2, 0.4]\n        - [0.8, 0.6]\n" +
           kAgents,
       7, "pond.obstacles[0].shape[0]", "crosses itself"},
      {"obstacle_unknown_shape_key",
       kHead + "  obstacles:\n    - name: rock\n      shap: []\n" + kAgents, 6,
       "pond.obstacles[0].shap", "did you mean 'shape'?"},
      {"pose_outside_pond",
       kHead + "agents:\n  placement:\n    rule: explicit\n    poses:\n      - [0.5, 0.5, 0]\n"
               "      - [2.5, 0.5, 0]\n",
       9, "agents.placement.poses[1]", "is outside the pond"},
      {"pose_inside_obstacle",
       kHead + kRock +
           "agents:\n  placement:\n    rule: explicit\n    poses:\n"
           "      - [1.0, 0.5]\n",
       11, "agents.placement.poses[0]", "inside obstacle 'rock'"},
      {"pose_too_close_to_wall",
       kHead + "agents:\n  placement:\n    rule: explicit\n    poses: [[0.02, 0.5]]\n", 7,
       "agents.placement.poses[0]", "from the pond wall"},
      {"poses_too_close_together",
       kHead + "agents:\n  placement:\n    rule: explicit\n    poses:\n      - [0.5, 0.5]\n"
               "      - [0.53, 0.5]\n",
       9, "agents.placement.poses[1]", "poses 0 and 1 are 0.03 m apart"},
      {"more_agents_than_poses",
       kHead + "agents:\n  count: 3\n  placement:\n    rule: explicit\n    poses: [[0.5, 0.5]]\n",
       5, "agents.count", "lists only 1 poses"},
      {"key_for_another_rule",
       kHead + "agents:\n  count: 2\n  placement:\n    rule: grid\n"
               "    poses: [[0.5, 0.5]]\n",
       8, "agents.placement.poses", "used only by rule explicit"},
      {"negative_count", kHead + "agents:\n  count: -3\n  placement: {rule: grid}\n", 5,
       "agents.count", "must be at least 1, got -3"},
      {"zero_count", kHead + "agents:\n  count: 0\n  placement: {rule: grid}\n", 5, "agents.count",
       "must be at least 1, got 0"},
      {"too_many_agents_for_the_pond",
       kHead + "agents:\n  count: 5000\n  placement: {rule: grid}\n", 5, "agents.count",
       "cannot place 5000 agents in the pond"},
      {"negative_seed", "seed: -1\n" + kHead + kAgents, 1, "seed", "must not be negative"},
      {"zero_swath", kHead + kAgents + "survey:\n  swath_m: 0\n", 9, "survey.swath_m",
       "must be greater than 0"},
      // issue #17 item 2: passed as 0 < w and planned for minutes; region 1.8 m x 0.8 m
      {"swath_implies_too_many_lanes", kHead + kAgents + "survey:\n  swath_m: 0.000001\n", 9,
       "survey.swath_m",
       "a 1e-06 m swath over the 1.8 m x 0.8 m survey region makes up to 1.8e+06 lanes (at most "
       "2000); use a swath_m of at least 0.0009 m"},
      {"default_swath_over_a_huge_region",
       "name: t\npond:\n  boundary: [[0, 0], [1000, 0], [1000, 1], [0, 1]]\n" + kAgents +
           "survey:\n  margin_m: 0\n",
       9, "survey.swath_m", "makes up to 8334 lanes (at most 2000)"},
      {"zero_plan_time_limit", kHead + kAgents + "survey:\n  plan_time_limit_s: 0\n", 9,
       "survey.plan_time_limit_s", "must be greater than 0"},
      // issue #17 item 5: a tracker (or sensor) that never measures validated
      {"tracker_never_measures", kHead + "  tracker: {rate_hz: 1e-300}\n" + kAgents, 4,
       "pond.tracker.rate_hz",
       "must be at least 0.1 (one measurement per guidance horizon: 0.24 m at 0.028 m/s is 8.6 "
       "s), got 1e-300"},
      {"sensor_never_samples", kHead + kAgents + "pollution:\n  sensor: {sample_rate_hz: 1e-300}\n",
       9, "pollution.sensor.sample_rate_hz", "must be at least 0.1"},
      {"realtime_factor_below_the_pond_range",
       kHead + kAgents + "clock:\n  realtime_factor: 1e-300\n", 9, "clock.realtime_factor",
       "must be at least 0.001"},
      {"screenshots_more_often_than_steps",
       kHead + kAgents + "outputs:\n  screenshot_every_s: 1e-300\n", 9,
       "outputs.screenshot_every_s", "must be 0 (none) or at least 0.1 s"},
      {"telemetry_rows_more_often_than_steps",
       kHead + kAgents + "outputs:\n  telemetry_every_s: 1e-300\n", 9, "outputs.telemetry_every_s",
       "must be 0 (every pond step) or at least 0.1 s"},
      {"log_checkpoints_too_often", kHead + kAgents + "outputs:\n  log_checkpoint_every_s: 0.5\n",
       9, "outputs.log_checkpoint_every_s", "must be 0 (never) or at least 10 s"},
      {"telemetry_rows_rarer_than_a_day", kHead + kAgents + "outputs:\n  telemetry_every_s: 1e6\n",
       9, "outputs.telemetry_every_s", "must be at most 86400"},
      {"record_not_an_mcap_file", kHead + kAgents + "outputs:\n  record: run.csv\n", 9,
       "outputs.record", "must be a file name ending in .mcap, got \"run.csv\""},
      {"foxglove_port_out_of_range",
       kHead + kAgents + "outputs:\n  render: false\n  foxglove: 99999\n", 10, "outputs.foxglove",
       "serve address '99999': port '99999' is not in 0..65535 (expected off or [ADDR:]PORT"},
      {"foxglove_not_an_address", kHead + kAgents + "outputs:\n  foxglove: \"pond:8766\"\n", 9,
       "outputs.foxglove", "'pond' is not a numeric IPv4 address or localhost"},
      {"infinite_number", kHead + "  current_m_s: [.inf, 0]\n" + kAgents, 4, "pond.current_m_s[0]",
       "expected a finite number, got '.inf'"},
      {"nan_number", kHead + kAgents + "survey:\n  swath_m: .nan\n", 9, "survey.swath_m",
       "expected a finite number"},
      {"overflowing_number", kHead + kAgents + "end:\n  max_time_s: 1e999\n", 9, "end.max_time_s",
       "expected a finite number"},
      {"survey_region_outside_pond",
       kHead + kAgents + "survey:\n  region:\n    rectangle: {min: [1, 0.2], max: [3, 0.8]}\n", 10,
       "survey.region", "not inside the pond"},
      {"survey_region_and_margin",
       kHead + kAgents + "survey:\n  margin_m: 0.2\n  region: [[0.5, 0.2], [1, 0.2], [1, 0.8]]\n",
       9, "survey.margin_m", "give one or the other"},
      {"margin_too_large", kHead + kAgents + "survey:\n  margin_m: 0.6\n", 9, "survey.margin_m",
       "cannot inset the pond boundary"},
      {"retrieval_point_in_obstacle",
       kHead + kRock + kAgents.substr(0) + "survey:\n  retrieval_point: [1, 0.5]\n", 12,
       "survey.retrieval_point", "inside obstacle 'rock'"},
      {"source_outside_pond",
       kHead + kAgents + "pollution:\n  sources:\n    - {name: s, position: [5, 5]}\n", 10,
       "pollution.sources[0].position", "is outside the pond"},
      {"source_stops_before_it_starts",
       kHead + kAgents +
           "pollution:\n  sources:\n    - position: [1, 0.5]\n"
           "      start_s: 10\n      stop_s: 5\n",
       12, "pollution.sources[0].stop_s", "must be after start_s"},
      {"fault_agent_out_of_range",
       kHead + kAgents + "faults:\n  - {kind: kill, agent: 5, at_s: 1}\n", 9, "faults[0].agent",
       "agent 5 does not exist: the mission has 2 agents"},
      {"fault_unknown_kind", kHead + kAgents + "faults:\n  - {kind: explode, agent: 0, at_s: 1}\n",
       9, "faults[0].kind", "unknown value 'explode'"},
      {"fault_unknown_arg",
       kHead + kAgents +
           "faults:\n  - kind: brownout\n    agent: 0\n    at_s: 1\n"
           "    args: {duraton_s: 1}\n",
       12, "faults[0].args.duraton_s", "did you mean 'duration_s'?"},
      {"fault_missing_required_arg", kHead + kAgents + "faults:\n  - {kind: dds_delay, at_s: 1}\n",
       9, "faults[0].args.delay_s", "needs args.delay_s"},
      {"fault_missing_agent", kHead + kAgents + "faults:\n  - {kind: kill, at_s: 1}\n", 9,
       "faults[0].agent", "missing required key 'agent'"},
      {"fault_agent_not_allowed",
       kHead + kAgents + "faults:\n  - {kind: server_crash, agent: 1, at_s: 1}\n", 9,
       "faults[0].agent", "not per agent"},
      {"fault_after_the_end",
       kHead + kAgents + "end: {max_time_s: 100}\nfaults:\n  - {kind: kill, agent: 0, at_s: 200}\n",
       10, "faults[0].at_s", "would never happen"},
      {"frame_too_small", kHead + kAgents + "outputs:\n  frame_width: 2\n", 9,
       "outputs.frame_width", "between 16 and 8192"},
      {"start_area_outside_pond",
       kHead + "  start_area: {rectangle: {min: [-1, 0], max: [0.5, 0.5]}}\n" + kAgents, 4,
       "pond.start_area", "not inside the pond boundary"},
  };
}

class MissionErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("swima_mission_errors_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path Write(const std::string& name, const std::string& text) {
    const auto path = dir_ / (name + ".yaml");
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  std::filesystem::path dir_;
};

TEST_F(MissionErrors, EachBrokenFileNamesFileLineAndKey) {
  for (const BrokenCase& c : Cases()) {
    SCOPED_TRACE(c.name + ":\n" + c.text);
    const auto path = Write(c.name, c.text);
    try {
      (void)LoadMission(path);
      ADD_FAILURE() << "loaded without error";
    } catch (const MissionError& e) {
      const std::string what = e.what();
      EXPECT_EQ(e.file(), path.string()) << what;
      EXPECT_EQ(e.line(), c.line) << what;
      EXPECT_EQ(e.key_path(), c.key_path) << what;
      EXPECT_NE(what.find(c.phrase), std::string::npos) << what;
      // the message leads with file:line:column and then the key path.
      std::string lead = path.string();
      if (c.line > 0) lead += ":" + std::to_string(c.line) + ":";
      EXPECT_EQ(what.rfind(lead, 0), 0u) << what;
      if (!c.key_path.empty()) {
        EXPECT_NE(what.find(": " + c.key_path + ": "), std::string::npos) << what;
      }
      if (c.line > 0) {
        EXPECT_GT(e.column(), 0) << what;
      }
    }
  }
}

TEST_F(MissionErrors, MissingFile) {
  const auto path = dir_ / "no_such_mission.yaml";
  try {
    (void)LoadMission(path);
    FAIL() << "loaded a missing file";
  } catch (const MissionError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(std::string(e.what()), path.string() + ": cannot open mission file: no such file");
  }
}

TEST_F(MissionErrors, DirectoryInsteadOfFile) {
  try {
    (void)LoadMission(dir_);
    FAIL() << "loaded a directory";
  } catch (const MissionError& e) {
    EXPECT_NE(std::string(e.what()).find("it is a directory"), std::string::npos);
  }
}

TEST_F(MissionErrors, MessageFormat) {
  const MissionError located("m.yaml", 12, 5, "agents.count", "must be at least 1, got 0");
  EXPECT_STREQ(located.what(), "m.yaml:12:5: agents.count: must be at least 1, got 0");
  const MissionError file_level("m.yaml", 0, 0, "", "the mission file is empty");
  EXPECT_STREQ(file_level.what(), "m.yaml: the mission file is empty");
  const std::runtime_error& base = located;  // catchable as a runtime_error
  EXPECT_NE(std::string(base.what()).find("agents.count"), std::string::npos);
}

}  // namespace
}  // namespace swima::mission
