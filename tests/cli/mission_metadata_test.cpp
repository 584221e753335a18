// The swarm_mission metadata of a recording (cli/mission_metadata.h): written from a run's
// mission and flags, read back into the same mission; a missing or malformed entry named.
#include "cli/mission_metadata.h"

#include <gtest/gtest.h>

#include <string>

#include "mission/mission_error.h"

namespace swima::cli {
namespace {

MissionArgs PondArgs() {
  MissionArgs a;
  a.mission_file = std::string(SWIMA_SOURCE_DIR) + "/missions/pond_survey.yaml";
  return a;
}

TEST(MissionMetadata, ReadsBackAsTheRunsMission) {
  MissionArgs a = PondArgs();
  a.seed = 3;
  a.agents = 5;
  a.duration_s = 12.3;
  a.faults = {"kill:2@4"};
  const mission::Mission run = LoadWithOverrides(a);
  const auto entries = MissionMetadata(a, run);
  EXPECT_EQ(entries.at("seed"), "3");
  EXPECT_EQ(entries.at("agents"), "5");
  EXPECT_EQ(entries.at("mission"), run.name);
  EXPECT_EQ(entries.at("clock"), "lockstep");
  EXPECT_EQ(entries.at("swarm_version"), SWIMA_VERSION);
  const mission::Mission back = MissionFromMetadata(entries, "run.mcap");
  EXPECT_EQ(back.name, run.name);
  EXPECT_EQ(back.seed, 3u);
  EXPECT_EQ(back.agents.count, 5u);
  EXPECT_EQ(back.end.max_time_s, 12.3);  // exactly: %.17g
  ASSERT_EQ(back.faults.size(), run.faults.size());
  EXPECT_EQ(back.faults.back().at_s, 4.0);
  EXPECT_EQ(back.pond.obstacles.size(), run.pond.obstacles.size());
}

TEST(MissionMetadata, WithoutFlagsTheYamlIsTheFilesText) {
  const MissionArgs a = PondArgs();
  const auto entries = MissionMetadata(a, LoadWithOverrides(a));
  EXPECT_EQ(entries.at("mission_yaml"), MissionText(a));
  EXPECT_NE(entries.at("mission_yaml").find("name: pond_survey"), std::string::npos);
  EXPECT_EQ(entries.at("mission_file"), a.mission_file);
}

TEST(MissionMetadata, BadEntriesAreNamed) {
  const MissionArgs a = PondArgs();
  const auto good = MissionMetadata(a, LoadWithOverrides(a));
  const auto error = [](const std::map<std::string, std::string>& entries) -> std::string {
    try {
      (void)MissionFromMetadata(entries, "run.mcap");
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  auto missing = good;
  missing.erase("seed");
  EXPECT_NE(error(missing).find("no 'seed' entry"), std::string::npos) << error(missing);
  auto bad = good;
  bad["agents"] = "eight";
  EXPECT_NE(error(bad).find("'agents' is not a number: \"eight\""), std::string::npos)
      << error(bad);
  bad = good;
  bad["duration_s"] = "12s";
  EXPECT_NE(error(bad).find("'duration_s' is not a number"), std::string::npos);
  auto broken = good;
  broken["mission_yaml"] = "name: [unclosed\n";
  try {
    (void)MissionFromMetadata(broken, "run.mcap");
    ADD_FAILURE() << "a broken mission_yaml loaded";
  } catch (const mission::MissionError& e) {
    EXPECT_NE(std::string(e.what()).find("run.mcap (swarm_mission)"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace swima::cli
