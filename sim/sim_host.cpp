#include "sim_host.h"

#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>
#include <utility>

#include "mission_setup.h"
#include "sim_controls.h"
#include "sim_faults.h"
#include "sim_resume.h"

namespace swima::sim {
namespace {

bool LinkDown(const AgentSlot& a, double t, util::Rng& rng) {
  if (t >= a.link_down_until_s) return false;
  return a.link_loss_fraction >= 1.0 || rng.Uniform() < a.link_loss_fraction;
}

// Starts the run's wall clock, then the DDS configuration (before any participant).
SimClock::time_point StartWallClock() {
  const auto now = SimClock::now();
  dds::UseProjectConfigUnlessSet();
  return now;
}

double SecondsSince(SimClock::time_point start) {
  return std::chrono::duration<double>(SimClock::now() - start).count();
}

}  // namespace

SimHost::SimHost(const mission::Mission& m, const SimOptions& opt, const std::atomic<bool>& stop,
                 ServerOwnerNotifier notify_server_owner)
    : wall_start_(StartWallClock()),
      config_(MakeSimConfig(m, opt)),
      start_poses_(mission::StartPoses(m)),
      state_(PondDefFromMission(m), TrackerFromMission(m), start_poses_.size(), m.seed),
      ports_(std::make_unique<PondPorts>(opt, static_cast<uint32_t>(state_.agents.size()))),
      stop_(stop),
      notify_server_owner_(std::move(notify_server_owner)),
      pool_(opt.threads),
      on_server_crash_([this](size_t index, double at_s, const mission::ServerCrash& crash) {
        OnServerCrash(config_, state_, replay_.get(), notify_server_owner_, index, at_s, crash);
      }) {
  AddAgents(config_, start_poses_, state_);
  const bool handshake = config_.lockstep && opt.wait_for_server;
  if (handshake) AwaitServerDiscovery(config_, *ports_, state_, stop_);
  startup_.discovery_s = SecondsSince(wall_start_);
  if (handshake && !opt.resume) AwaitServerReady(config_, *ports_, stop_);
  startup_.startup_s = SecondsSince(wall_start_);
  if (opt.resume)
    replay_ =
        std::make_unique<CommandReplay>(missionlog::LogPath(opt.out_dir), state_.agents.size());
  if (!opt.out_dir.empty()) telemetry_csv_ = OpenTelemetryCsv(opt.out_dir);
  state_.link_rng.Seed(util::StreamSeed(m.seed, 0, 5));
  run_start_ = last_progress_ = SimClock::now();
  state_.pacing.factor = opt.realtime_factor;
  state_.pacing.wall_anchor = run_start_;
}

// The pipeline; each phase below is one block of the step (MuJoCo's mj_step reads the same way).
bool SimHost::Step() {
  // physics steps, and the firmware's 1 kHz ticks within each
  for (uint64_t k = 0; k < config_.ticks_per_step; k += config_.ticks_per_physics) {
    ApplyFaults();
    ReceiveRadio();
    TickAgents();
    StepPhysics();
    Sense();
    SendSamples();
    PaceToWallClock();
  }
  // the control step's end: tracker poses, telemetry, the clock; then the server's turn
  BeginPublishing();
  Publish();
  HandleControls();
  AwaitLockstep();
  return !Ended();
}

SimSummary SimHost::Run() {
  while (state_.t < config_.duration_s - 1e-9) {
    if (stop_.load()) {
      state_.end_reason = "stopped";
      break;
    }
    if (!Step()) break;
    ReportProgress();
  }
  // a last clock sample marks the end
  dds::Clock end{};
  end.step = state_.step;
  end.time_s = state_.t;
  end.paused = true;
  ports_->clock_writer.Write(end);

  SimSummary summary;
  summary.end_reason = state_.end_reason;
  summary.sim_time_s = state_.t;
  summary.wall_s = SecondsSince(wall_start_);
  summary.threads = pool_.threads();
  if (!config_.options.out_dir.empty())
    WriteSimReport(config_, state_, ports_->commands, replay_.get(), summary, startup_);
  return summary;
}

// the mission's faults due now, and the end of those whose time is over
void SimHost::ApplyFaults() {
  ApplyDueFaults(*config_.mission, state_, on_server_crash_);
  ExpireFaults(state_);
}

// real time: the radio mailbox, every physics step (serially: one random stream for the link)
void SimHost::ReceiveRadio() {
  if (config_.lockstep) return;
  ports_->commands.Poll();
  for (size_t i = 0; i < state_.agents.size(); ++i) {
    AgentSlot& a = state_.agents[i];
    const firmware::CommandMailbox box = ports_->commands.Collect(static_cast<uint32_t>(i));
    if (box.fresh && !LinkDown(a, state_.t, state_.link_rng)) a.pending = box;
  }
}

// in parallel: each agent's firmware ticks through the step against the last step's yaw
// rate; the tails' thrust is averaged over the step (sim/agent_coupling.h)
void SimHost::TickAgents() {
  pool_.For(state_.agents.size(), [&](size_t i) {
    AgentSlot& a = state_.agents[i];
    coupling::TickThroughPhysicsStep(config_.def, config_.ticks_per_physics, a.state, a.coupling,
                                     a.pending, state_.pond, a.body);
  });
}

void SimHost::StepPhysics() {
  state_.pond.Step(config_.physics_dt_s);
  state_.tick += config_.ticks_per_physics;
  state_.t = static_cast<double>(state_.tick) * config_.dt_s;
}

// in parallel: odometry and each agent's concentration sensor; then the tracker, serially
void SimHost::Sense() {
  const double t = state_.t;
  pool_.For(state_.agents.size(), [&](size_t i) {
    AgentSlot& a = state_.agents[i];
    const world::BodyState bs = state_.pond.State(a.body);
    a.distance_m += std::hypot(bs.x_m - a.last_x, bs.y_m - a.last_y);
    a.last_x = bs.x_m;
    a.last_y = bs.y_m;
    a.last_psi = bs.psi_rad;
    StepStallMeter(a.stall, t, bs.x_m, bs.y_m, Swimming(a.state));
    const double c = world::Concentration(config_.field, bs.x_m, bs.y_m, t);
    a.reading = models::StepConcentrationSensor(config_.sensor, a.sensor, c, config_.physics_dt_s, a.sensor_rng);
  });
  if (t + 1e-9 < state_.next_tracker_s) return;
  state_.next_tracker_s += config_.tracker_period_s;
  for (size_t i = 0; i < state_.agents.size(); ++i) {
    const AgentSlot& a = state_.agents[i];
    state_.tracker.Measure(i, t, a.last_x, a.last_y, a.last_psi);
  }
}

// each agent's samples at the sensor's rate, kept on board until they can be sent
void SimHost::SendSamples() {
  const double t = state_.t;
  const bool crashed = state_.counters.crash_signals != 0;
  for (size_t i = 0; i < state_.agents.size(); ++i) {
    AgentSlot& a = state_.agents[i];
    if (t + 1e-9 < a.next_sample_s) continue;
    a.next_sample_s += config_.sample_period_s;
    if (a.state.power.mcu_powered && !a.state.off &&
        firmware::FirmwareReport(a.state.fw).mode != firmware::FirmwareMode::kBooting &&
        !a.state.hung) {
      dds::PollutionSample s{};
      s.agent_id = static_cast<uint32_t>(i);
      s.seq = ++a.sample_seq;
      s.time_s = t;
      s.reading = a.reading;
      a.queued_samples.push_back(s);  // kept on board until the link carries it
    }
    // on board until a reader is there too: a writer with no reader matched keeps only the
    // last qos::kSampleReplayDepth for the next one (a restarted server); after a server
    // crash, until the server's own reader is back (a user's tool acknowledging them would
    // let the writer drop them); free-run has no server to wait for
    if (!a.queued_samples.empty() && t >= a.link_down_until_s && !state_.resume.hold_samples &&
        (!config_.options.wait_for_server ||
         (crashed ? a.node->ServerSampleReaderMatched() : a.node->SampleReaderMatched()))) {
      for (const auto& q : a.queued_samples) a.node->PublishSample(q);
      state_.counters.samples_sent += a.queued_samples.size();
      a.queued_samples.clear();
    }
  }
}

void SimHost::PaceToWallClock() {
  if (config_.lockstep) return;
  const Pacing& p = state_.pacing;
  const auto due =
      p.wall_anchor + std::chrono::duration_cast<SimClock::duration>(
                          std::chrono::duration<double>((state_.t - p.t_anchor) / p.factor));
  std::this_thread::sleep_until(due);
}

// a new control step: is it one the resumed log holds?
void SimHost::BeginPublishing() {
  ++state_.step;
  state_.replaying = replay_ && replay_->Covers(state_.step);
  ResumeState& r = state_.resume;
  if (r.hold_samples && SimClock::now() >= r.hold_samples_until) r.hold_samples = false;
  r.step_poses.clear();
  r.step_telemetry.clear();
  // outputs.telemetry_every_s: rows at the step on (or just past) each multiple of it
  const double every_s = config_.mission->outputs.telemetry_every_s;
  state_.telemetry_rows = every_s <= 0 || state_.t + 1e-9 >= state_.next_telemetry_row_s;
  if (every_s > 0 && state_.telemetry_rows)
    state_.next_telemetry_row_s = (std::floor((state_.t + 1e-9) / every_s) + 1) * every_s;
}

// tracker poses, telemetry and the clock (resume: while replaying, nothing leaves)
void SimHost::Publish() {
  uint32_t poses = 0, telemetry = 0;
  for (size_t i = 0; i < state_.agents.size(); ++i) PublishAgent(i, poses, telemetry);
  dds::Clock& ck = state_.resume.step_clock;
  ck = dds::Clock{};
  ck.step = state_.step;
  ck.time_s = state_.t;
  ck.paused = false;
  ck.poses_published = poses;
  ck.telemetry_published = telemetry;
  if (!state_.replaying) ports_->clock_writer.Write(ck);
}

void SimHost::PublishAgent(size_t i, uint32_t& poses, uint32_t& telemetry) {
  AgentSlot& a = state_.agents[i];
  const double t = state_.t;
  ResumeState& r = state_.resume;
  const auto delivered = state_.tracker.Deliver(i, t);
  if (!delivered.empty()) {
    const auto& p = delivered.back();
    dds::TrackerPose tp{};
    tp.agent_id = static_cast<uint32_t>(i);
    tp.seq = static_cast<uint32_t>(state_.step);
    tp.stamp_s = p.stamp_s;
    tp.x_m = p.x_m;
    tp.y_m = p.y_m;
    tp.psi_rad = p.psi_rad;
    if (!state_.replaying) ports_->tracker_writer.Write(tp);
    r.step_poses.push_back(tp);
    ++state_.counters.tracker_sent;
    ++poses;
  }
  if (LinkDown(a, t, state_.link_rng)) return;  // the radio link is down: no telemetry
  if (a.state.hung) return;  // a hung MCU services no radio: the agent falls silent
  const auto fw = firmware::FirmwareReport(a.state.fw);
  dds::AgentTelemetry tm{};
  tm.agent_id = static_cast<uint32_t>(i);
  tm.seq = static_cast<uint32_t>(state_.step);  // one per step: a gap is a lost sample
  ++a.telemetry_seq;
  tm.time_s = t;
  tm.psi_hat_rad = fw.psi_hat_rad;
  tm.psi_dot_hat_rad_s = fw.rate_hat_rad_s;
  tm.psi_d_rad = fw.psi_d_rad;
  tm.u1 = fw.u1;
  tm.u2 = fw.u2;
  tm.battery_v = a.state.power.last_terminal_v;
  tm.soc = a.state.cell.soc;
  tm.firmware_state = dds::ToWireFirmwareState(AgentHealthOf(a.state));
  tm.brownouts = a.state.counters.brownouts;
  tm.commands_rejected =
      fw.commands_rejected + ports_->commands.counters(tm.agent_id).rejected_nonfinite;
  // at most one telemetry sample per agent and step (the topic keeps the last one per agent):
  // while delayed, the due one of the queue; after, the backlog is superseded
  const dds::AgentTelemetry* out = &tm;
  if (t < a.delay_until_s) {
    a.delayed.push_back(tm);
    out = a.delayed.front().time_s + a.delay_s <= t + 1e-9 ? &a.delayed.front() : nullptr;
  } else {
    a.delayed.clear();
  }
  if (out) {
    if (!state_.replaying) a.node->PublishTelemetry(*out);
    r.step_telemetry.emplace_back(i, *out);
    ++state_.counters.telemetry_sent;
    ++telemetry;
  }
  if (out && out != &tm) a.delayed.pop_front();
  if (telemetry_csv_ && state_.telemetry_rows)
    WriteTelemetryRow(telemetry_csv_, tm, AgentHealthOf(a.state));
}

// SimControl samples (sim_controls.h); real time: a pause holds the clock, listening
void SimHost::HandleControls() {
  Pacing& p = state_.pacing;
  auto handle = [&] {
    for (const auto& c : ports_->control_reader.Take()) {
      if (!c.valid()) continue;
      const SimControlDecision d =
          DecideSimControl(c.data(), config_.lockstep, state_.agents.size());
      switch (d.action) {
        case SimControlAction::kPause:
          p.paused = true;
          break;
        case SimControlAction::kResume:
          if (p.paused) {
            p.wall_anchor = SimClock::now();
            p.t_anchor = state_.t;
          }
          p.paused = false;
          break;
        case SimControlAction::kSpeed:
          p.wall_anchor = SimClock::now();
          p.t_anchor = state_.t;
          p.factor = d.realtime_factor;
          break;
        case SimControlAction::kEnd:
          state_.end_requested = true;
          break;
        case SimControlAction::kKill:
          state_.agents[d.agent_id].state.off = true;
          break;
        case SimControlAction::kRejected:
          ++state_.counters.controls_rejected;
          continue;
      }
      ++state_.counters.controls_applied;
    }
  };
  handle();
  while (p.paused && !stop_.load()) {
    ports_->control_reader.WaitForData(std::chrono::milliseconds(50));
    handle();
  }
}

// lockstep: the server acknowledges the step, and every live agent has its command
void SimHost::AwaitLockstep() {
  if (state_.replaying) {
    ReplayCommands(*replay_, state_);
    return;
  }
  if (!config_.lockstep || !config_.options.wait_for_server) return;
  const bool acked = AwaitStepAck(config_, state_, *ports_, stop_);
  // the ack follows the commands; give the pond's reader the time to have them all
  CommandRouter& commands = ports_->commands;
  const double t = state_.t;
  auto waiting = [&] {
    for (size_t i = 0; i < state_.agents.size(); ++i) {
      const AgentSlot& a = state_.agents[i];
      if (a.state.off || t < a.link_down_until_s) continue;
      if (commands.counters(static_cast<uint32_t>(i)).newest_seq < state_.step) return true;
    }
    return false;
  };
  const auto cmd_start = SimClock::now();
  for (commands.Poll(); acked && waiting() && SimClock::now() - cmd_start < std::chrono::seconds(5);
       commands.Poll())
    commands.WaitForData(std::chrono::milliseconds(1));
  for (size_t i = 0; i < state_.agents.size(); ++i) {
    AgentSlot& a = state_.agents[i];
    const auto id = static_cast<uint32_t>(i);
    if (a.state.off || t < a.link_down_until_s) {
      commands.Discard(id);  // lost on the radio link
      continue;
    }
    const firmware::CommandMailbox box = commands.Collect(id);
    if (box.fresh) a.pending = box;
  }
}

// end conditions: the server ended the run, or every battery is empty
bool SimHost::Ended() {
  if (state_.end_requested) {
    state_.end_reason = "survey_complete";
    return true;
  }
  bool any_alive = false;
  for (const auto& a : state_.agents)
    if (!a.state.off && a.state.cell.soc > 0.0 &&
        (a.state.power.mcu_powered || a.state.counters.brownouts < 1000))
      any_alive = true;
  if (config_.mission->end.when_batteries_empty && !any_alive) {
    state_.end_reason = "batteries_empty";
    return true;
  }
  return false;
}

void SimHost::ReportProgress() {
  if (config_.options.quiet || SimClock::now() - last_progress_ <= std::chrono::seconds(2)) return;
  last_progress_ = SimClock::now();
  const double wall = std::chrono::duration<double>(last_progress_ - run_start_).count();
  size_t alive = 0;
  for (const auto& a : state_.agents)
    alive += !a.state.off && a.state.power.mcu_powered && a.state.counters.brownouts == 0;
  std::fprintf(stderr, "sim t=%.1f s  real-time factor %.1f  agents alive %zu/%zu\n", state_.t,
               state_.t / std::max(wall, 1e-9), alive, state_.agents.size());
}

SimSummary RunSim(const mission::Mission& m, const SimOptions& opt, const std::atomic<bool>& stop) {
  ServerOwnerNotifier notify;
  if (opt.notify_pid > 0) {
    // `swarm run` kills the server (and maybe restarts it) on SIGUSR1, value: the fault index
    notify = [pid = static_cast<pid_t>(opt.notify_pid)](size_t fault_index) {
      union sigval v {};
      v.sival_int = static_cast<int>(fault_index);
      sigqueue(pid, SIGUSR1, v);
    };
  }
  SimHost host(m, opt, stop, std::move(notify));
  return host.Run();
}

}  // namespace swima::sim
