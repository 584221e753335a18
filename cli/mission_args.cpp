#include "mission_args.h"

#include "mission/load_mission.h"

namespace swima::cli {

void AddMissionOptions(CLI::App* cmd, MissionArgs& a, bool positional) {
  if (positional)
    cmd->add_option("mission", a.mission_file, "Mission file (YAML)")->capture_default_str();
  cmd->add_option("--seed", a.seed, "Random seed (overrides the mission's)");
  cmd->add_option("--agents", a.agents, "Number of agents (the mission's placement rule)")
      ->check(CLI::Range(static_cast<size_t>(1), static_cast<size_t>(100000)));
  cmd->add_option("--duration", a.duration_s, "Cap on simulated seconds")
      ->check(CLI::Range(0.0, 1e7));
  cmd->add_option("--realtime", a.realtime,
                  "Real-time mode, paced at X times the wall clock (default: lockstep)")
      ->check(CLI::Range(0.0, 1e6));
  cmd->add_option("--out", a.out_dir, "Output directory")->capture_default_str();
  cmd->add_option("--domain", a.domain, "DDS domain id")->check(CLI::Range(0, 232));
  cmd->add_flag("--quiet", a.quiet, "No progress line");
}

mission::Mission LoadWithOverrides(const MissionArgs& a) {
  mission::Mission m = mission::LoadMission(a.mission_file);
  if (a.seed) m.seed = *a.seed;
  if (a.agents) m = mission::WithAgentCount(std::move(m), *a.agents);
  if (a.duration_s) m.end.max_time_s = *a.duration_s;
  return m;
}

std::vector<std::string> ForwardedFlags(const MissionArgs& a) {
  std::vector<std::string> f = {a.mission_file, "--out", a.out_dir, "--domain",
                                std::to_string(a.domain)};
  if (a.seed) f.insert(f.end(), {"--seed", std::to_string(*a.seed)});
  if (a.agents) f.insert(f.end(), {"--agents", std::to_string(*a.agents)});
  if (a.duration_s) f.insert(f.end(), {"--duration", std::to_string(*a.duration_s)});
  if (a.realtime > 0) f.insert(f.end(), {"--realtime", std::to_string(a.realtime)});
  if (a.quiet) f.push_back("--quiet");
  return f;
}

}  // namespace swima::cli
