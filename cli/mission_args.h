// Flags shared by `swarm sim`, `swarm server` and `swarm run`, and the mission they load.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mission/mission.h"

namespace swima::cli {

inline constexpr const char* kDefaultMission = "missions/pond_survey.yaml";

struct MissionArgs {
  std::string mission_file = kDefaultMission;
  std::optional<uint64_t> seed;
  std::optional<size_t> agents;
  std::optional<double> duration_s;
  double realtime = 0;    // --realtime X; 0: the mission file's clock decides
  bool lockstep = false;  // --lockstep: lockstep whatever the mission file's clock says
  std::string out_dir = "out";
  uint32_t domain = 0;
  bool quiet = false;
  std::vector<std::string> faults;
  bool no_render = false;
  std::optional<double> screenshot_every_s;
  std::string record;               // --record FILE.mcap; empty: the mission's outputs.record
  std::optional<unsigned> threads;  // worker threads of each process; none: one per core
  std::string serve;                // [ADDR:]PORT of the web UI; empty: none
  std::string url_file;             // where the server writes the UI's URL once it listens
  std::string foxglove;             // [ADDR:]PORT of the Foxglove server; empty: next to serve
  std::string foxglove_url_file;    // where the server writes its ws:// URL once it listens
  std::string secure_dir;  // DDS Security credentials (scripts/make_security.sh); empty: open
};

void AddMissionOptions(CLI::App* cmd, MissionArgs& a, bool with_mission_positional = true);

// Loads the mission and applies the overrides (--realtime X or --lockstep replace the mission
// file's clock). Throws mission::MissionError.
mission::Mission LoadWithOverrides(const MissionArgs& a);

// The text LoadWithOverrides parses: the mission file's, with the command line's faults added.
// Throws mission::MissionError when the file cannot be read.
std::string MissionText(const MissionArgs& a);

// The run's real-time factor from the mission's clock (after the overrides); 0: lockstep.
double RealtimeFactor(const mission::Mission& m);

// The mission file to open: the default one is also found from outside the source tree.
std::string ResolveMissionPath(const std::string& file);

// The flags to hand to the child processes of `swarm run`.
std::vector<std::string> ForwardedFlags(const MissionArgs& a);

}  // namespace swima::cli
