// The mission a recording was made of, as the MCAP Metadata record "swarm_mission" that
// `swarm run --record` writes (through the server's recorder) and `swarm replay` reads, so a
// replay needs no --mission: the mission file's text, the run's seed, agent count and duration,
// its clock and the swarm version that recorded it.
#pragma once

#include <map>
#include <string>

#include "mission/mission.h"
#include "mission_args.h"

namespace swima::cli {

inline constexpr const char* kMissionMetadataName = "swarm_mission";

// Entries: mission_yaml (the text the run parsed: the mission file's, with the command line's
// --fault entries added), mission_file (where it was), mission (its name), seed, agents,
// duration_s (the run's, after --seed / --agents / --duration), clock ("lockstep" or
// "realtime <factor>"), swarm_version. `m` is LoadWithOverrides(a).
std::map<std::string, std::string> MissionMetadata(const MissionArgs& a, const mission::Mission& m);

// The mission of a "swarm_mission" record: mission_yaml parsed (as `source`, which its error
// messages name), then its seed, agents and duration_s. Throws mission::MissionError for a
// mission that does not load, std::invalid_argument naming a missing or malformed entry.
mission::Mission MissionFromMetadata(const std::map<std::string, std::string>& entries,
                                     const std::string& source);

}  // namespace swima::cli
