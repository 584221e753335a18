// `swarm sim --resume`: the pond re-simulates the steps a mission log (OUT/mission.log) holds,
// taking each step's commands from the log instead of DDS, so that it reaches the server's
// resume point in the state the logged run had; then it goes live.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "agents/firmware/hal.h"
#include "missionlog/mission_log.h"

namespace swima::sim {

class CommandReplay {
 public:
  // Reads the log. Throws missionlog::LogError (file and problem) for a bad log (a lockstep one
  // with a gap in its steps), and std::invalid_argument when its steps were made for another
  // number of agents. A real-time log (header "realtime" > 0) may skip steps: a server that
  // falls behind the pond decides only the newest clock it has.
  CommandReplay(const std::string& log_path, size_t agents);

  uint64_t last_step() const { return steps_.empty() ? 0 : steps_.back().step; }
  double last_time_s() const { return steps_.empty() ? 0 : steps_.back().time_s; }
  // True while `step` is one the log holds (replay it: publish nothing, take logged commands).
  bool Covers(uint64_t step) const { return step >= 1 && step <= last_step(); }
  // The command the server sent `agent` at `step`, as the radio hands it to the firmware. At a
  // step the log skipped nothing arrived: the box holds the last command, not fresh.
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
  // The last logged step at or before `step`; nullptr before the first.
  const Step* LastAtOrBefore(uint64_t step) const;
  std::vector<Step> steps_;  // increasing steps (lockstep: steps_[k].step == k + 1)
};

}  // namespace swima::sim
