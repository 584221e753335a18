// `swarm sim --resume`: the pond re-simulates the steps a mission log (OUT/mission.log) holds,
// taking each step's commands from the log instead of DDS, so that it reaches the server's
// resume point in the state the logged run had; then it goes live.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "firmware/hal.h"
#include "mission_server/mission_log.h"

namespace swima::sim {

class CommandReplay {
 public:
  // Reads the log. Throws missionlog::LogError (file and problem) for a bad log, and
  // std::invalid_argument when its steps were made for another number of agents.
  CommandReplay(const std::string& log_path, size_t agents);

  uint64_t last_step() const { return steps_.empty() ? 0 : steps_.back().step; }
  double last_time_s() const { return steps_.empty() ? 0 : steps_.back().time_s; }
  // True while `step` is one the log holds (replay it: publish nothing, take logged commands).
  bool Covers(uint64_t step) const { return step >= 1 && step <= last_step(); }
  // The command the server sent `agent` at `step`, as the radio hands it to the firmware.
  firmware::CommandMailbox Command(uint64_t step, uint32_t agent) const;
  // The server ended the run after `step` (survey complete).
  bool EndRun(uint64_t step) const;

 private:
  struct Step {
    uint64_t step;
    double time_s;
    bool end_run;
    std::vector<missionlog::LoggedCommand> commands;
  };
  const Step& At(uint64_t step) const;
  std::vector<Step> steps_;  // steps_[k].step == k + 1 (lockstep logs have no gaps)
};

}  // namespace swima::sim
