#include "mission_metadata.h"

#include <charconv>
#include <cstdio>
#include <stdexcept>

#include "mission/load_mission.h"

#ifndef SWIMA_VERSION
#define SWIMA_VERSION "unknown"
#endif

namespace swima::cli {
namespace {

std::string Exact(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);  // reads back to the same double
  return buf;
}

const std::string& Entry(const std::map<std::string, std::string>& entries, const char* key) {
  const auto it = entries.find(key);
  if (it == entries.end())
    throw std::invalid_argument(std::string("no '") + key + "' entry in its " +
                                kMissionMetadataName + " metadata");
  return it->second;
}

template <class T>
T Number(const std::map<std::string, std::string>& entries, const char* key) {
  const std::string& text = Entry(entries, key);
  T v{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty())
    throw std::invalid_argument(std::string(kMissionMetadataName) + " entry '" + key +
                                "' is not a number: \"" + text + "\"");
  return v;
}

}  // namespace

std::map<std::string, std::string> MissionMetadata(const MissionArgs& a,
                                                   const mission::Mission& m) {
  const bool lockstep = m.clock.mode == mission::ClockMode::kLockstep;
  return {{"mission_yaml", MissionText(a)},
          {"mission_file", ResolveMissionPath(a.mission_file)},
          {"mission", m.name},
          {"seed", std::to_string(m.seed)},
          {"agents", std::to_string(m.agents.count)},
          {"duration_s", Exact(m.end.max_time_s)},
          {"clock", lockstep ? "lockstep" : "realtime " + Exact(m.clock.realtime_factor)},
          {"swarm_version", SWIMA_VERSION}};
}

mission::Mission MissionFromMetadata(const std::map<std::string, std::string>& entries,
                                     const std::string& source) {
  const std::string& yaml = Entry(entries, "mission_yaml");
  const auto seed = Number<uint64_t>(entries, "seed");
  const auto agents = Number<std::size_t>(entries, "agents");
  const auto duration_s = Number<double>(entries, "duration_s");
  mission::Mission m = mission::ParseMission(yaml, source + " (" + kMissionMetadataName + ")");
  m.seed = seed;
  m = mission::WithAgentCount(std::move(m), agents);
  m.end.max_time_s = duration_s;
  return m;
}

}  // namespace swima::cli
