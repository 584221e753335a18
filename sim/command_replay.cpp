#include "command_replay.h"

#include <stdexcept>

namespace swima::sim {

CommandReplay::CommandReplay(const std::string& log_path, size_t agents) {
  const missionlog::MissionLog log = missionlog::ReadMissionLog(log_path);
  for (const auto& s : log.steps) {
    if (s.step != steps_.size() + 1)
      throw missionlog::LogError(log_path + ": step " + std::to_string(s.step) + " follows step " +
                                 std::to_string(steps_.size()) + " (a lockstep log has no gaps)");
    if (s.commands.size() != agents)
      throw std::invalid_argument(log_path + ": step " + std::to_string(s.step) + " has " +
                                  std::to_string(s.commands.size()) + " commands for " +
                                  std::to_string(agents) + " agents");
    steps_.push_back({s.step, s.time_s, s.end_run, s.commands});
  }
}

const CommandReplay::Step& CommandReplay::At(uint64_t step) const {
  if (!Covers(step))
    throw std::out_of_range("CommandReplay: step " + std::to_string(step) + " is not in the log");
  return steps_[step - 1];
}

firmware::CommandMailbox CommandReplay::Command(uint64_t step, uint32_t agent) const {
  const auto& c = At(step).commands.at(agent);
  firmware::CommandMailbox box;
  box.fresh = true;
  box.seq = static_cast<uint32_t>(step);
  box.heading_rad = c.heading_rad;
  box.enable = c.enable != 0;
  return box;
}

bool CommandReplay::EndRun(uint64_t step) const {
  return At(step).end_run;
}

}  // namespace swima::sim
