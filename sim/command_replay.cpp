#include "command_replay.h"

#include <algorithm>
#include <stdexcept>

namespace swima::sim {

CommandReplay::CommandReplay(const std::string& log_path, size_t agents) {
  const missionlog::MissionLog log = missionlog::ReadMissionLog(log_path);
  const bool lockstep = log.header.value("realtime", 0.0) <= 0;  // cli's LogHeader
  for (const auto& s : log.steps) {
    // the reader has checked that the steps increase
    if (lockstep && s.step != steps_.size() + 1)
      throw missionlog::LogError(log_path + ": step " + std::to_string(s.step) + " follows step " +
                                 std::to_string(steps_.size()) + " (a lockstep log has no gaps)");
    if (s.commands.size() != agents)
      throw std::invalid_argument(log_path + ": step " + std::to_string(s.step) + " has " +
                                  std::to_string(s.commands.size()) + " commands for " +
                                  std::to_string(agents) + " agents");
    steps_.push_back({s.step, s.time_s, s.end_run, s.commands});
  }
}

const CommandReplay::Step* CommandReplay::LastAtOrBefore(uint64_t step) const {
  if (!Covers(step))
    throw std::out_of_range("CommandReplay: step " + std::to_string(step) + " is not in the log");
  const auto after = std::upper_bound(steps_.begin(), steps_.end(), step,
                                      [](uint64_t k, const Step& s) { return k < s.step; });
  return after == steps_.begin() ? nullptr : &*(after - 1);
}

firmware::CommandMailbox CommandReplay::Command(uint64_t step, uint32_t agent) const {
  firmware::CommandMailbox box;
  const Step* s = LastAtOrBefore(step);
  if (s == nullptr) return box;  // before the server's first decision
  const auto& c = s->commands.at(agent);
  box.fresh = s->step == step;
  box.seq = static_cast<uint32_t>(s->step);
  box.heading_rad = c.heading_rad;
  box.enable = c.enable != 0;
  return box;
}

bool CommandReplay::EndRun(uint64_t step) const {
  const Step* s = LastAtOrBefore(step);
  return s != nullptr && s->step == step && s->end_run;
}

}  // namespace swima::sim
