// The pond's run split as MuJoCo splits mjModel from mjData: SimConfig is what the mission and
// the options fix before the first step (constant), SimState everything a step changes.
#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "agent_coupling.h"
#include "agent_node.h"
#include "agents/agent.h"
#include "agents/models/concentration_sensor.h"
#include "dds/swima_dds.h"
#include "mission/mission.h"
#include "sim_options.h"
#include "stall_meter.h"
#include "world/pollution.h"
#include "world/pond.h"
#include "world/tracker.h"

namespace swima::sim {

using SimClock = std::chrono::steady_clock;

// Constant for the run.
struct SimConfig {
  const mission::Mission* mission = nullptr;
  SimOptions options;
  AgentDef def;
  world::PollutionField field;
  models::ConcentrationSensorParams sensor;
  bool lockstep = true;
  double dt_s = 0;  // the firmware tick
  double duration_s = 0;
  uint64_t ticks_per_step = 0;     // firmware ticks per control step (kControlStepS)
  uint64_t ticks_per_physics = 0;  // firmware ticks per physics step (world::kPhysicsStepS)
  double physics_dt_s = 0;
  double tracker_period_s = 0;
  double sample_period_s = 0;
};

// One agent's share of the run.
struct AgentSlot {
  AgentState state;
  world::BodyId body;
  std::unique_ptr<AgentNode> node;
  firmware::CommandMailbox pending;  // arrived, not yet ticked
  coupling::CouplingState coupling;
  models::ConcentrationSensorState sensor;
  util::Rng sensor_rng;
  uint32_t telemetry_seq = 0;
  uint32_t sample_seq = 0;
  double next_sample_s = 0;
  double distance_m = 0;
  StallMeter stall;                             // swimming without headway (sim/stall_meter.h)
  double retrieval_x_m = 0, retrieval_y_m = 0;  // survey.retrieval_point, else its start
  double last_x = 0, last_y = 0, last_psi = 0;  // after the last physics step
  double reading = 0;                           // the sensor's output, likewise
  // faults
  double link_down_until_s = -1;  // dds_loss: nothing to or from the agent until then
  double link_loss_fraction = 0;
  double delay_s = 0;         // dds_delay: telemetry leaves delay_s late ...
  double delay_until_s = -1;  // ... until then
  std::deque<dds::AgentTelemetry> delayed;
  double hang_until_s = -1;
  double tracker_dropout_until_s = -1;
  std::vector<dds::PollutionSample> queued_samples;  // kept while the link is down
};

// What the sim_report.json counts.
struct SimCounters {
  uint64_t telemetry_sent = 0, samples_sent = 0, tracker_sent = 0;
  uint32_t faults_applied = 0, controls_applied = 0, controls_rejected = 0;
  uint64_t replayed_commands = 0, republished_steps = 0, crash_signals = 0;
};

// Resume and server crashes (docs/resume.md).
struct ResumeState {
  double crash_grace_s = 0;  // a server_crash with a restart due: wait for the new server
  // after a server_crash the agents keep their samples on board until the dead server's DDS
  // readers are gone (its lease): a keep-all writer blocks on a reader that never acknowledges
  SimClock::time_point hold_samples_until;
  bool hold_samples = false;
  // what this step published, for a resumed server that asks for it again
  std::vector<dds::TrackerPose> step_poses;
  std::vector<std::pair<size_t, dds::AgentTelemetry>> step_telemetry;
  dds::Clock step_clock{};
};

// Real-time pacing, re-anchored when the speed changes or after a pause.
struct Pacing {
  double factor = 0;
  SimClock::time_point wall_anchor;
  double t_anchor = 0;
  bool paused = false;
};

// Everything a step changes.
struct SimState {
  SimState(const world::PondDef& pond_def, const world::TrackerParams& tracker_params,
           size_t agent_count, uint64_t seed)
      : pond(pond_def), tracker(tracker_params, agent_count, seed), agents(agent_count) {}

  world::Pond pond;
  world::Tracker tracker;
  std::vector<AgentSlot> agents;
  uint64_t tick = 0, step = 0;
  double t = 0, next_tracker_s = 0;
  size_t next_fault = 0;  // the next fault of the mission to apply
  // outputs.telemetry_every_s: this step writes telemetry.csv rows; the next multiple due
  bool telemetry_rows = true;
  double next_telemetry_row_s = 0;
  util::Rng link_rng;          // the radio link's losses, one stream for every agent
  bool replaying = false;      // this step is one the resumed log holds: publish nothing
  bool end_requested = false;  // the server ended the run (survey complete)
  std::string end_reason = "time_limit";
  Pacing pacing;
  ResumeState resume;
  SimCounters counters;
};

}  // namespace swima::sim
