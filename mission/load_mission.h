// Reading and validating mission files (docs/mission_file.md is the schema).
//
//   const Mission m = LoadMission("missions/pond_survey.yaml");
//   const Mission run = WithAgentCount(m, 20);        // swarm run ... --agents 20
//   const std::vector<StartPose> poses = StartPoses(run);
//
// Every problem with the file is a MissionError naming the file, the line and column and the
// key path; no other exception escapes for any input text.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "mission/mission.h"
#include "mission/mission_error.h"

namespace swima::mission {

// Mission files larger than this are refused (no real mission comes near it).
inline constexpr std::size_t kMaxMissionFileBytes = 16 * 1024 * 1024;
// Upper bound for agents.count and for --agents.
inline constexpr std::size_t kMaxAgents = 100000;

// Reads, parses and validates a mission file.
Mission LoadMission(const std::filesystem::path& file);

// Parses and validates mission text; `file_name` is what messages call it.
Mission ParseMission(std::string_view yaml_text, const std::string& file_name = "<string>");

// The mission with agents.count replaced (the CLI's --agents): checks that the placement
// rule fits agent_count agents and that every fault names an agent below agent_count.
Mission WithAgentCount(Mission mission, std::size_t agent_count);

// A fault's arguments as mission files name them, with the values the loader filled (defaults
// included; infinity: for the rest of the run), in name order. For display: the names live only
// in the loader's table.
struct FaultArgument {
  std::string_view name;
  double value;
};
std::vector<FaultArgument> FaultArguments(const Fault& fault);

}  // namespace swima::mission
