// What `swarm sim` is told on its command line, what it returns, and the edge to the owner of
// the mission server's process.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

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
  unsigned threads = 0;  // the agents' pool, the caller included (options.threads resolved)
};

// The edge to whoever owns the mission server's process (`swarm run`): told of each
// server_crash fault as it falls due, with the fault's index in the mission.
using ServerOwnerNotifier = std::function<void(size_t fault_index)>;

// The control step: tracker poses, telemetry and lockstep handshakes happen at this rate.
constexpr double kControlStepS = 0.1;

}  // namespace swima::sim
