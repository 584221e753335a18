// The mission server's data, MuJoCo's way: ServerConfig is what a run does not change (the
// mission, the options and what follows from them), ServerState everything a step changes.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dds/sample.h"
#include "dds/topic_traits.h"
#include "frame_builder.h"
#include "inputs.h"
#include "mission/mission.h"
#include "mission/placement.h"
#include "missionlog/mission_log.h"
#include "pace_meter.h"
#include "sample_locator.h"
#include "sample_store.h"
#include "server.h"

namespace swima::server {

using SteadyClock = std::chrono::steady_clock;

struct ServerConfig {
  const mission::Mission& m;  // the caller's: outlives the server
  ServerOptions opt;
  std::vector<mission::StartPose> poses;
  size_t n = 0;                 // agents
  double track_window_s = 0;    // how long SampleLocator keeps poses (TrackWindowS)
  std::string log_path;         // OUT/mission.log
  std::string checkpoint_path;  // OUT/mission.ckpt
  unsigned threads = 1;         // plan and map threads (--threads; 0 there: one per core)
};
ServerConfig MakeServerConfig(const mission::Mission& m, const ServerOptions& opt);

// Stamps and sample times beyond the pond's clock + this are bogus (hostile or corrupt: one pose
// at 1e300 would end an agent's track) and are not located.
inline constexpr double kClockSlackS = 60.0;

// Lockstep bookkeeping: what the pond said it published so far, and what has arrived.
struct LockstepCounts {
  uint64_t poses_expected = 0, telemetry_expected = 0;
  uint64_t poses_arrived = 0, telemetry_arrived = 0;
};

// server_report.json's "dds" figures (and what it derives from them).
struct ServerCounters {
  uint64_t telemetry_received = 0, tracker_received = 0, rejected = 0, commands_sent = 0;
  uint64_t repeats_ignored = 0;          // inputs the pond sent again for a resumed server
  uint64_t samples_from_the_future = 0;  // kept for samples.csv, not located
  uint64_t liveliness_lost = 0;          // agents whose telemetry lease lapsed (real time)
};

// server_report.json's "resume" figures.
struct ResumeFigures {
  uint64_t resumed_from_step = 0, replayed_steps = 0, command_mismatches = 0;
  uint64_t log_dropped_bytes = 0;
  uint64_t checkpoint_step = 0;  // restored from OUT/mission.ckpt; 0: the log from step 1
};

// rt/swarm/mission_status as sent (server_status.cpp)
struct StatusFigures {
  double next_s = 0;  // the next once-a-second sample's simulated time
  std::string phase;  // of the last sample
  uint64_t sent = 0;
};

struct ServerState {
  explicit ServerState(const ServerConfig& cfg);

  // what the server knows of the pond
  std::vector<AgentView> agents;
  std::vector<AgentDisplay> display;
  SampleStore samples;
  // where each sample was taken: the poses within track_window_s of each agent's newest
  SampleLocator locator;
  std::vector<SampleLocator::Located> located;
  std::map<dds::PublicationHandle, uint32_t> writer_agent;  // telemetry writer -> agent
  ServerSummary summary;  // sim_time_s: the pond's clock as the server last saw it

  // the decision of the last step
  std::vector<dds::HeadingCommand> last_commands;
  bool last_end_run = false;

  LockstepCounts lockstep;
  ServerCounters counters;
  ResumeFigures resume;
  StatusFigures status;
  // the mission log: every input taken (repeats aside) and every step's commands
  std::optional<missionlog::LogWriter> log;
  // outputs.log_checkpoint_every_s: the next checkpoint's simulated time, checkpoints written
  double next_checkpoint_s = 0;
  uint32_t checkpoints = 0;

  // rendering: screenshots on the simulated clock, frames for viewers on the wall clock
  double next_shot_s;
  uint32_t frame_seq = 0, screenshots = 0;
  // the web UI's view of the pond's controls
  uint32_t control_seq = 0;
  double realtime_factor = 1.0;  // as asked: --realtime, then the UI's speed
  PaceMeter pace;                // as kept: the pond's clock over the wall's
  bool ui_paused = false;

  // a resumed lockstep server asks the pond to publish its current step again until a live
  // step is through: the pond's volatile samples of that step went to the dead server
  bool resync;
  // lockstep: step 0 is the server's "ready", repeated until a clock comes (SendReady)
  bool announce_ready;

  // wall clock
  SteadyClock::time_point last_state_wall, last_progress, last_frame_wall, last_request, last_ready,
      last_clock;
};

}  // namespace swima::server
