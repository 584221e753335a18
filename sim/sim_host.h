// `swarm sim`: hosts the pond (Box2D world, walls, obstacles, overhead tracker, pollution
// truth) and its agents, each agent its own DDS participant. One simulation clock, owned
// here. Lockstep: after each control step the pond waits for the server's StepAck and for
// every live agent's command of that step, so a seed gives the same run on any load.
// Real time: paced to the wall clock times a factor; nobody waits for anybody.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>

#include "mission/mission.h"

namespace swima::sim {

struct SimOptions {
  uint32_t domain_id = 0;
  double realtime_factor = 0;  // 0: lockstep
  double duration_s = -1;      // < 0: the mission's max_time
  std::string out_dir;         // empty: no files
  bool quiet = false;
  bool wait_for_server = true;   // lockstep: wait for StepAck (false: free-run, no server)
  double server_timeout_s = 30;  // lockstep: give up when the server is silent this long
  double ready_timeout_s = 900;  // lockstep: the server's plan may take this long (N = 10,000)
  unsigned threads = 0;          // for the agents' firmware and sensors; 0: one per core
  std::string security_dir;      // non-empty: DDS Security with these files (dds/security.h)
  // --resume: re-simulate the steps of OUT/mission.log with its commands, then go live
  bool resume = false;
  int notify_pid = 0;  // > 0: at a server_crash fault, SIGUSR1 (value: fault index) to this pid
};

struct SimSummary {
  std::string end_reason;
  double sim_time_s = 0;
  double wall_s = 0;
};

// Runs the mission to its end, or until `stop` becomes true (end_reason "stopped").
// Throws std::runtime_error on a lost server in lockstep.
SimSummary RunSim(const mission::Mission& mission, const SimOptions& options,
                  const std::atomic<bool>& stop);

// The control step: tracker poses, telemetry and lockstep handshakes happen at this rate.
constexpr double kControlStepS = 0.1;

}  // namespace swima::sim
