// `swarm sim`: hosts the pond (Box2D world, walls, obstacles, overhead tracker, pollution
// truth) and its agents, each agent its own DDS participant. One simulation clock, owned
// here. Lockstep: after each control step the pond waits for the server's StepAck and for
// every live agent's command of that step, so a seed gives the same run on any load.
// Real time: paced to the wall clock times a factor; nobody waits for anybody.
#pragma once

#include <atomic>
#include <fstream>
#include <memory>
#include <vector>

#include "command_replay.h"
#include "mission/mission.h"
#include "mission/placement.h"
#include "parallel_for.h"
#include "sim_faults.h"
#include "sim_options.h"
#include "sim_report.h"
#include "sim_setup.h"
#include "sim_state.h"

namespace swima::sim {

// The pond's run, one control step at a time (SimConfig constant, SimState mutable). The
// constructor sets up (sim_setup.h): participants, agents, the lockstep start, --resume.
class SimHost {
 public:
  // Throws std::runtime_error on a lost server in lockstep, or a bad resume log.
  SimHost(const mission::Mission& mission, const SimOptions& options, const std::atomic<bool>& stop,
          ServerOwnerNotifier notify_server_owner = {});

  // One control step (kControlStepS): physics steps with the firmware ticking between them,
  // then the step's publishing and the lockstep handshake. False: the run has ended
  // (state().end_reason says why).
  bool Step();
  // Steps to the end, or until `stop` (end_reason "stopped"); writes sim_report.json.
  SimSummary Run();

  const SimConfig& config() const { return config_; }
  const SimState& state() const { return state_; }

 private:
  void ApplyFaults();
  void ReceiveRadio();
  void TickAgents();
  void StepPhysics();
  void Sense();
  void SendSamples();
  void PaceToWallClock();
  void BeginPublishing();
  void Publish();
  void PublishAgent(size_t i, uint32_t& poses, uint32_t& telemetry);
  void HandleControls();
  void AwaitLockstep();
  bool Ended();
  void ReportProgress();

  SimClock::time_point wall_start_;
  const SimConfig config_;
  const std::vector<mission::StartPose> start_poses_;
  SimState state_;
  std::unique_ptr<PondPorts> ports_;
  const std::atomic<bool>& stop_;
  ServerOwnerNotifier notify_server_owner_;
  ParallelPool pool_;
  ServerCrashEdge on_server_crash_;  // a server_crash fault, through ApplyFaults
  std::unique_ptr<CommandReplay> replay_;
  std::ofstream telemetry_csv_;
  SimStartup startup_;
  SimClock::time_point run_start_, last_progress_;
};

// Runs the mission to its end, or until `stop` becomes true (end_reason "stopped"); at a
// server_crash fault, SIGUSR1 to options.notify_pid (when > 0). Throws std::runtime_error on a
// lost server in lockstep.
SimSummary RunSim(const mission::Mission& mission, const SimOptions& options,
                  const std::atomic<bool>& stop);

}  // namespace swima::sim
