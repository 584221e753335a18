#include "sim_host.h"

#include <signal.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>
#include <vector>

#include "agent_coupling.h"
#include "agent_node.h"
#include "command_replay.h"
#include "command_router.h"
#include "mission/placement.h"
#include "mission_setup.h"
#include "parallel_for.h"
#include "sim_controls.h"

namespace swima::sim {
namespace {

using Clock = std::chrono::steady_clock;

struct AgentSlot {
  AgentState state;
  world::BodyId body;
  std::unique_ptr<AgentNode> node;
  firmware::CommandMailbox pending;  // arrived, not yet ticked
  coupling::CouplingState coupling;
  world::SensorState sensor;
  models::Rng sensor_rng;
  uint32_t telemetry_seq = 0;
  uint32_t sample_seq = 0;
  double next_sample_s = 0;
  double distance_m = 0;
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

bool LinkDown(const AgentSlot& a, double t, models::Rng& rng) {
  if (t >= a.link_down_until_s) return false;
  return a.link_loss_fraction >= 1.0 || rng.Uniform() < a.link_loss_fraction;
}

uint8_t WireState(AgentHealth h) {
  return static_cast<uint8_t>(h);
}

// Applies the faults due by t (mission file and --fault), in file order.
void ApplyFaults(const mission::Mission& m, size_t& next, double t, std::vector<AgentSlot>& agents,
                 world::Tracker& tracker, uint32_t& applied) {
  while (next < m.faults.size() && m.faults[next].at_s <= t + 1e-9) {
    const mission::Fault& f = m.faults[next++];
    ++applied;
    auto each = [&](auto&& fn) {
      if (f.agent) {
        if (*f.agent < agents.size()) fn(agents[*f.agent], *f.agent);
      } else {
        for (size_t i = 0; i < agents.size(); ++i) fn(agents[i], i);
      }
    };
    switch (f.kind) {
      case mission::FaultKind::kKill:
        each([](AgentSlot& a, size_t) { a.state.off = true; });
        break;
      case mission::FaultKind::kBrownout:
        each([&](AgentSlot& a, size_t) {
          a.state.forced_reset_until_s = t + mission::FaultArg(f, "duration_s");
        });
        break;
      case mission::FaultKind::kWireBurnout:
        each([&](AgentSlot& a, size_t) {
          const int tail = static_cast<int>(mission::FaultArg(f, "tail"));
          a.state.sma[tail == 2 ? 1 : 0].burnt = true;
        });
        break;
      case mission::FaultKind::kFirmwareHang:
        each([&](AgentSlot& a, size_t) {
          a.state.hung = true;
          a.hang_until_s = t + mission::FaultArg(f, "duration_s");
        });
        break;
      case mission::FaultKind::kTrackerDropout:
        each([&](AgentSlot& a, size_t i) {
          tracker.SetDropout(i, true);
          a.tracker_dropout_until_s = t + mission::FaultArg(f, "duration_s");
        });
        break;
      case mission::FaultKind::kDdsLoss:
        each([&](AgentSlot& a, size_t) {
          a.link_down_until_s = t + mission::FaultArg(f, "duration_s");
          a.link_loss_fraction = mission::FaultArg(f, "loss_fraction");
        });
        break;
      case mission::FaultKind::kDdsDelay:  // the agent's telemetry arrives delay_s late
        each([&](AgentSlot& a, size_t) {
          a.delay_s = mission::FaultArg(f, "delay_s");
          a.delay_until_s = t + mission::FaultArg(f, "duration_s");
        });
        break;
      case mission::FaultKind::kServerCrash:
        break;  // acted on by `swarm run` (it owns the server process)
    }
  }
}

}  // namespace

SimSummary RunSim(const mission::Mission& m, const SimOptions& opt, const std::atomic<bool>& stop) {
  const auto wall_start = Clock::now();
  dds::UseProjectConfigUnlessSet();
  const AgentDef def = AgentDefFromMission(m);
  world::Pond pond(PondDefFromMission(m));
  const world::PollutionField field = FieldFromMission(m);
  const world::SensorParams sensor = SensorFromMission(m);
  const auto poses = mission::StartPoses(m);
  world::Tracker tracker(TrackerFromMission(m), poses.size(), m.seed);

  // the pond's own participant: tracker, clock, control
  // (created before any agent's: Cyclone checks the process's participants against its grant)
  std::optional<dds::SecurityFiles> pond_security;
  if (!opt.security_dir.empty())
    pond_security = dds::SecurityFilesFor(opt.security_dir, dds::SecurityRole::kPond);
  dds::Participant pond_participant(opt.domain_id, "swima-pond", pond_security);
  dds::Writer<dds::TrackerPose> tracker_writer(pond_participant);
  dds::Writer<dds::Clock> clock_writer(pond_participant);
  dds::Reader<dds::StepAck> ack_reader(pond_participant);
  dds::Reader<dds::SimControl> control_reader(pond_participant);
  CommandRouter commands(pond_participant, static_cast<uint32_t>(poses.size()));

  std::vector<AgentSlot> agents(poses.size());
  for (size_t i = 0; i < poses.size(); ++i) {
    AgentSlot& a = agents[i];
    const auto id = static_cast<uint32_t>(i);
    a.state = MakeAgentState(def, m.seed, AgentId{id});
    a.body = pond.AddSwimmer(poses[i].position_m.x, poses[i].position_m.y, poses[i].heading_rad);
    std::optional<dds::SecurityFiles> agent_security;
    if (!opt.security_dir.empty())
      agent_security = dds::SecurityFilesFor(opt.security_dir, dds::SecurityRole::kAgent, id);
    a.node = std::make_unique<AgentNode>(opt.domain_id, id, agent_security);
    a.sensor_rng.Seed(models::StreamSeed(m.seed, id, 4));
    a.last_x = poses[i].position_m.x;
    a.last_y = poses[i].position_m.y;
  }
  // lockstep: nothing may be published before the server listens (volatile topics)
  if (opt.realtime_factor <= 0 && opt.wait_for_server) {
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(opt.server_timeout_s));
    for (;;) {
      bool all = clock_writer.MatchedSubscriptions() > 0 &&
                 tracker_writer.MatchedSubscriptions() > 0 &&
                 ack_reader.MatchedPublications() > 0 && commands.MatchedWithServer();
      for (const auto& a : agents) all = all && a.node->MatchedWithServer();
      if (all) break;
      if (stop.load()) break;
      if (Clock::now() > deadline)
        throw std::runtime_error("lockstep: no mission server matched on DDS domain " +
                                 std::to_string(opt.domain_id) + " within " +
                                 std::to_string(opt.server_timeout_s) +
                                 " s (start 'swarm server', or use --free-run)");
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  const double discovery_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  // lockstep: the server's "ready" (StepAck of step 0) says its plan is made and it hears
  // every agent; only then step 1 (a resumed run's server re-syncs instead: docs/resume.md)
  if (opt.realtime_factor <= 0 && opt.wait_for_server && !opt.resume) {
    const auto wait_start = Clock::now();
    for (bool ready = false; !ready && !stop.load();) {
      for (const auto& s : ack_reader.Take())
        if (s.valid() && s.data().participant_id == 0 && s.data().step == 0) ready = true;
      if (ready) break;
      if (Clock::now() - wait_start > std::chrono::duration<double>(opt.ready_timeout_s))
        throw std::runtime_error(
            "lockstep: the mission server matched but sent no ready StepAck "
            "(step 0) within " +
            std::to_string(opt.ready_timeout_s) + " s (is it still planning?)");
      ack_reader.WaitForData(std::chrono::milliseconds(50));
    }
  }
  const double startup_s = std::chrono::duration<double>(Clock::now() - wall_start).count();

  // --- resume and server crashes (docs/resume.md)
  // --resume: steps 1..L of OUT/mission.log are re-simulated with the logged commands and
  // publish nothing but samples (the server keeps each (agent, seq) once); then live.
  std::unique_ptr<CommandReplay> replay;
  if (opt.resume)
    replay = std::make_unique<CommandReplay>(missionlog::LogPath(opt.out_dir), poses.size());
  uint64_t replayed_commands = 0, republished_steps = 0, crash_signals = 0;
  double crash_grace_s = 0;  // a server_crash with a restart due: wait for the new server
  size_t next_crash = 0;     // next fault to look at for server_crash
  // after a server_crash the agents keep their samples on board until the dead server's DDS
  // readers are gone (its lease): a keep-all writer blocks on a reader that never acknowledges
  auto hold_samples_until = Clock::now();
  bool hold_samples = false;
  // what this step published, for a resumed server that asks for it again
  std::vector<dds::TrackerPose> step_poses;
  std::vector<std::pair<size_t, dds::AgentTelemetry>> step_telemetry;
  // server_crash faults due by t: `swarm run` (notify_pid) kills the server, maybe restarts it;
  // the ones a resumed log already covers happened in the run that wrote it
  auto signal_server_crashes = [&](double t_now) {
    for (; next_crash < m.faults.size() && m.faults[next_crash].at_s <= t_now + 1e-9;
         ++next_crash) {
      const mission::Fault& f = m.faults[next_crash];
      if (f.kind != mission::FaultKind::kServerCrash) continue;
      if (replay && f.at_s <= replay->last_time_s() + kControlStepS + 1e-9) continue;
      const double restart_s = mission::FaultArg(f, "restart_after_s");
      if (std::isfinite(restart_s))
        crash_grace_s = std::max(restart_s, missionlog::kDeadServerLeaseS) + opt.server_timeout_s;
      ++crash_signals;
      if (opt.notify_pid > 0) {
        hold_samples_until =
            Clock::now() + std::chrono::duration_cast<Clock::duration>(
                               std::chrono::duration<double>(missionlog::kDeadServerLeaseS));
        hold_samples = true;
        union sigval v {};
        v.sival_int = static_cast<int>(next_crash);
        sigqueue(static_cast<pid_t>(opt.notify_pid), SIGUSR1, v);
      }
    }
  };

  const double dt = def.firmware.t_s;
  const double duration = opt.duration_s >= 0 ? opt.duration_s : m.end.max_time_s;
  const auto ticks_per_step = static_cast<uint64_t>(std::llround(kControlStepS / dt));
  const uint64_t ticks_per_physics = coupling::TicksPerPhysicsStep(def);
  if (ticks_per_step % ticks_per_physics != 0)
    throw std::runtime_error("the firmware tick (" + std::to_string(dt) +
                             " s) must divide the physics step " +
                             std::to_string(world::kPhysicsStepS) + " s");
  const double physics_dt = static_cast<double>(ticks_per_physics) * dt;
  ParallelPool pool(opt.threads);
  const double tracker_period = 1.0 / std::max(1e-3, tracker.params().rate_hz);
  const double sample_period = 1.0 / std::max(1e-3, sensor.sample_rate_hz);
  const bool lockstep = opt.realtime_factor <= 0;

  std::ofstream telemetry_csv;
  if (!opt.out_dir.empty()) {
    std::filesystem::create_directories(opt.out_dir);
    telemetry_csv.open(opt.out_dir + "/telemetry.csv");
    if (!telemetry_csv) throw std::runtime_error("cannot write " + opt.out_dir + "/telemetry.csv");
    telemetry_csv << "agent_id,seq,time_s,psi_hat_rad,psi_dot_hat_rad_s,psi_d_rad,u1,u2,battery_v,"
                     "soc,firmware_state,brownouts,commands_rejected\n";
  }

  uint64_t tick = 0, step = 0;
  double t = 0, next_tracker_s = 0;
  std::string end_reason = "time_limit";
  uint64_t telemetry_sent = 0, samples_sent = 0, tracker_sent = 0;
  uint32_t faults_applied = 0, controls_applied = 0, controls_rejected = 0;
  size_t next_fault = 0;
  models::Rng link_rng(models::StreamSeed(m.seed, 0, 5));
  const auto run_start = Clock::now();
  auto last_progress = run_start;
  // real-time pacing, re-anchored when the speed changes or after a pause
  double factor = opt.realtime_factor;
  auto wall_anchor = run_start;
  double t_anchor = 0;
  bool paused = false;
  bool end_requested = false;  // the server ended the run (survey complete)

  auto handle_controls = [&]() {
    for (const auto& c : control_reader.Take()) {
      if (!c.valid()) continue;
      const SimControlDecision d = DecideSimControl(c.data(), lockstep, agents.size());
      switch (d.action) {
        case SimControlAction::kPause:
          paused = true;
          break;
        case SimControlAction::kResume:
          if (paused) {
            wall_anchor = Clock::now();
            t_anchor = t;
          }
          paused = false;
          break;
        case SimControlAction::kSpeed:
          wall_anchor = Clock::now();
          t_anchor = t;
          factor = d.realtime_factor;
          break;
        case SimControlAction::kEnd:
          end_requested = true;
          break;
        case SimControlAction::kKill:
          agents[d.agent_id].state.off = true;
          break;
        case SimControlAction::kRejected:
          ++controls_rejected;
          continue;
      }
      ++controls_applied;
    }
  };

  while (t < duration - 1e-9) {
    if (stop.load()) {
      end_reason = "stopped";
      break;
    }
    // --- one control step: physics steps, and the firmware's 1 kHz ticks within each
    for (uint64_t k = 0; k < ticks_per_step; k += ticks_per_physics) {
      ApplyFaults(m, next_fault, t, agents, tracker, faults_applied);
      if (!lockstep) commands.Poll();  // real time: the radio mailbox, every physics step
      // serially: fault expiry and the radio link (one random stream for every agent)
      for (size_t i = 0; i < agents.size(); ++i) {
        AgentSlot& a = agents[i];
        if (a.state.hung && t >= a.hang_until_s) a.state.hung = false;
        if (a.tracker_dropout_until_s >= 0 && t >= a.tracker_dropout_until_s) {
          tracker.SetDropout(i, false);
          a.tracker_dropout_until_s = -1;
        }
        if (!lockstep) {
          const firmware::CommandMailbox box = commands.Collect(static_cast<uint32_t>(i));
          if (box.fresh && !LinkDown(a, t, link_rng)) a.pending = box;
        }
      }
      // in parallel: each agent's firmware ticks through the step against the last step's
      // yaw rate; the tails' thrust is averaged over the step (world::kPhysicsStepS)
      pool.For(agents.size(), [&](size_t i) {
        AgentSlot& a = agents[i];
        coupling::TickThroughPhysicsStep(def, ticks_per_physics, a.state, a.coupling, a.pending,
                                         pond, a.body);
      });
      pond.Step(physics_dt);
      tick += ticks_per_physics;
      t = static_cast<double>(tick) * dt;
      // in parallel: odometry and each agent's concentration sensor
      pool.For(agents.size(), [&](size_t i) {
        AgentSlot& a = agents[i];
        const world::BodyState bs = pond.State(a.body);
        a.distance_m += std::hypot(bs.x_m - a.last_x, bs.y_m - a.last_y);
        a.last_x = bs.x_m;
        a.last_y = bs.y_m;
        a.last_psi = bs.psi_rad;
        const double c = world::Concentration(field, bs.x_m, bs.y_m, t);
        a.reading = world::StepSensor(sensor, a.sensor, c, physics_dt, a.sensor_rng);
      });
      const bool measure = t + 1e-9 >= next_tracker_s;
      if (measure) next_tracker_s += tracker_period;
      for (size_t i = 0; i < agents.size(); ++i) {
        AgentSlot& a = agents[i];
        if (measure) tracker.Measure(i, t, a.last_x, a.last_y, a.last_psi);
        if (t + 1e-9 >= a.next_sample_s) {
          a.next_sample_s += sample_period;
          if (a.state.power.mcu_powered && !a.state.off &&
              a.state.fw.mode != firmware::FirmwareMode::kBooting && !a.state.hung) {
            dds::PollutionSample s{};
            s.agent_id = static_cast<uint32_t>(i);
            s.seq = ++a.sample_seq;
            s.time_s = t;
            s.reading = a.reading;
            a.queued_samples.push_back(s);  // kept on board until the link carries it
          }
          // on board until a reader is there too: a writer with no reader matched keeps only
          // the last qos::kSampleReplayDepth for the next one (a restarted server); after a
          // server crash, until the server's own reader is back (a user's tool acknowledging
          // them would let the writer drop them); free-run has no server to wait for
          if (!a.queued_samples.empty() && t >= a.link_down_until_s && !hold_samples &&
              (!opt.wait_for_server ||
               (crash_signals == 0 ? a.node->SampleReaderMatched()
                                   : a.node->ServerSampleReaderMatched()))) {
            for (const auto& q : a.queued_samples) a.node->PublishSample(q);
            samples_sent += a.queued_samples.size();
            a.queued_samples.clear();
          }
        }
      }
      if (!lockstep) {  // pace to the wall clock
        const auto due = wall_anchor + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>((t - t_anchor) / factor));
        std::this_thread::sleep_until(due);
      }
    }
    ++step;
    const bool replaying = replay && replay->Covers(step);  // resume: logged, publish nothing
    if (!replaying) signal_server_crashes(t);
    if (hold_samples && Clock::now() >= hold_samples_until) hold_samples = false;
    step_poses.clear();
    step_telemetry.clear();

    // --- publish: tracker poses, telemetry, the clock
    uint32_t poses_published = 0, telemetry_published = 0;
    for (size_t i = 0; i < agents.size(); ++i) {
      AgentSlot& a = agents[i];
      const auto delivered = tracker.Deliver(i, t);
      if (!delivered.empty()) {
        const auto& p = delivered.back();
        dds::TrackerPose tp{};
        tp.agent_id = static_cast<uint32_t>(i);
        tp.seq = static_cast<uint32_t>(step);
        tp.stamp_s = p.stamp_s;
        tp.x_m = p.x_m;
        tp.y_m = p.y_m;
        tp.psi_rad = p.psi_rad;
        if (!replaying) tracker_writer.Write(tp);
        step_poses.push_back(tp);
        ++tracker_sent;
        ++poses_published;
      }
      if (LinkDown(a, t, link_rng)) continue;  // the radio link is down: no telemetry
      if (a.state.hung) continue;  // a hung MCU services no radio: the agent falls silent
      const auto fw = firmware::FirmwareReport(a.state.fw);
      dds::AgentTelemetry tm{};
      tm.agent_id = static_cast<uint32_t>(i);
      tm.seq = static_cast<uint32_t>(step);  // one per step: a gap is a lost sample
      ++a.telemetry_seq;
      tm.time_s = t;
      tm.psi_hat_rad = fw.psi_hat_rad;
      tm.psi_dot_hat_rad_s = fw.rate_hat_rad_s;
      tm.psi_d_rad = fw.psi_d_rad;
      tm.u1 = fw.u1;
      tm.u2 = fw.u2;
      tm.battery_v = a.state.power.last_terminal_v;
      tm.soc = a.state.cell.soc;
      tm.firmware_state = WireState(AgentHealthOf(a.state));
      tm.brownouts = a.state.counters.brownouts;
      tm.commands_rejected =
          a.state.fw.counters.commands_rejected + commands.counters(tm.agent_id).rejected_nonfinite;
      // at most one telemetry sample per agent and step (the topic keeps the last one per
      // agent): while delayed, the due one of the queue; after, the backlog is superseded
      const dds::AgentTelemetry* out = &tm;
      if (t < a.delay_until_s) {
        a.delayed.push_back(tm);
        out = a.delayed.front().time_s + a.delay_s <= t + 1e-9 ? &a.delayed.front() : nullptr;
      } else {
        a.delayed.clear();
      }
      if (out) {
        if (!replaying) a.node->PublishTelemetry(*out);
        step_telemetry.emplace_back(i, *out);
        ++telemetry_sent;
        ++telemetry_published;
      }
      if (out && out != &tm) a.delayed.pop_front();
      if (telemetry_csv) {
        telemetry_csv << tm.agent_id << ',' << tm.seq << ',' << tm.time_s << ',' << tm.psi_hat_rad
                      << ',' << tm.psi_dot_hat_rad_s << ',' << tm.psi_d_rad << ',' << tm.u1 << ','
                      << tm.u2 << ',' << tm.battery_v << ',' << tm.soc << ','
                      << AgentHealthName(AgentHealthOf(a.state)) << ',' << tm.brownouts << ','
                      << tm.commands_rejected << '\n';
      }
    }
    dds::Clock ck{};
    ck.step = step;
    ck.time_s = t;
    ck.paused = false;
    ck.poses_published = poses_published;
    ck.telemetry_published = telemetry_published;
    if (!replaying) clock_writer.Write(ck);
    handle_controls();
    while (paused && !stop.load()) {  // real time only: hold the clock, keep listening
      control_reader.WaitForData(std::chrono::milliseconds(50));
      handle_controls();
    }

    // --- lockstep: the server acknowledges the step, and every live agent has its command
    if (replaying) {  // resume: the logged commands, as the radio would have delivered them
      for (size_t i = 0; i < agents.size(); ++i) {
        AgentSlot& a = agents[i];
        if (a.state.off || t < a.link_down_until_s) continue;
        a.pending = replay->Command(step, static_cast<uint32_t>(i));
        ++replayed_commands;
      }
      if (replay->EndRun(step)) end_requested = true;
    } else if (lockstep && opt.wait_for_server) {
      const auto wait_start = Clock::now();
      bool acked = false;
      while (!acked) {
        for (const auto& s : ack_reader.Take()) {
          if (!s.valid()) continue;
          if (s.data().participant_id == missionlog::kRepublishRequestId) {
            // a resumed server has steps 1..L: this step again (its repeats are ignored there)
            if (s.data().step + 1 != step && s.data().step != step) continue;
            for (const auto& tp : step_poses) tracker_writer.Write(tp);
            for (const auto& [i, tm] : step_telemetry) agents[i].node->PublishTelemetry(tm);
            clock_writer.Write(ck);
            ++republished_steps;
          } else if (s.data().step >= step) {
            acked = true;
            if (s.data().end_run) end_requested = true;
          }
        }
        if (acked) break;
        if (stop.load()) break;
        if (Clock::now() - wait_start >
            std::chrono::duration<double>(opt.server_timeout_s + crash_grace_s))
          throw std::runtime_error("lockstep: no StepAck from the mission server for step " +
                                   std::to_string(step) + " within " +
                                   std::to_string(opt.server_timeout_s + crash_grace_s) + " s");
        ack_reader.WaitForData(std::chrono::milliseconds(50));
      }
      // the ack follows the commands; give the pond's reader the time to have them all
      const auto cmd_start = Clock::now();
      auto waiting = [&] {
        for (size_t i = 0; i < agents.size(); ++i) {
          const AgentSlot& a = agents[i];
          if (a.state.off || t < a.link_down_until_s) continue;
          if (commands.counters(static_cast<uint32_t>(i)).newest_seq < step) return true;
        }
        return false;
      };
      for (commands.Poll();
           acked && waiting() && Clock::now() - cmd_start < std::chrono::seconds(5);
           commands.Poll())
        commands.WaitForData(std::chrono::milliseconds(1));
      for (size_t i = 0; i < agents.size(); ++i) {
        AgentSlot& a = agents[i];
        const auto id = static_cast<uint32_t>(i);
        if (a.state.off || t < a.link_down_until_s) {
          commands.Discard(id);  // lost on the radio link
          continue;
        }
        const firmware::CommandMailbox box = commands.Collect(id);
        if (box.fresh) a.pending = box;
      }
    }

    // --- end conditions
    if (end_requested) {
      end_reason = "survey_complete";
      break;
    }
    bool any_alive = false;
    for (const auto& a : agents)
      if (!a.state.off && a.state.cell.soc > 0.0 &&
          (a.state.power.mcu_powered || a.state.counters.brownouts < 1000))
        any_alive = true;
    if (m.end.when_batteries_empty && !any_alive) {
      end_reason = "batteries_empty";
      break;
    }
    if (!opt.quiet && Clock::now() - last_progress > std::chrono::seconds(2)) {
      last_progress = Clock::now();
      const double wall = std::chrono::duration<double>(last_progress - run_start).count();
      size_t alive = 0;
      for (const auto& a : agents)
        alive += !a.state.off && a.state.power.mcu_powered && a.state.counters.brownouts == 0;
      std::fprintf(stderr, "sim t=%.1f s  real-time factor %.1f  agents alive %zu/%zu\n", t,
                   t / std::max(wall, 1e-9), alive, agents.size());
    }
  }

  // a last clock sample marks the end
  dds::Clock end{};
  end.step = step;
  end.time_s = t;
  end.paused = true;
  clock_writer.Write(end);

  SimSummary summary;
  summary.end_reason = end_reason;
  summary.sim_time_s = t;
  summary.wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();

  if (!opt.out_dir.empty()) {
    nlohmann::json agents_json = nlohmann::json::array();
    for (size_t i = 0; i < agents.size(); ++i) {
      const AgentSlot& a = agents[i];
      agents_json.push_back(
          {{"id", i},
           {"distance_m", a.distance_m},
           {"energy_j", a.state.cell.energy_out_j},
           {"brownouts", a.state.counters.brownouts},
           {"final_state", AgentHealthName(AgentHealthOf(a.state))},
           {"final_soc", a.state.cell.soc},
           {"obstacle_contacts", pond.ObstacleContacts(a.body)},
           {"wall_contacts", pond.WallContacts(a.body)},
           {"commands_received", commands.counters(static_cast<uint32_t>(i)).received +
                                     (replay ? replay->last_step() : 0)},
           {"commands_rejected",
            a.state.fw.counters.commands_rejected +
                commands.counters(static_cast<uint32_t>(i)).rejected_nonfinite},
           {"samples_sent", a.sample_seq}});
    }
    nlohmann::json j = {
        {"mission", m.name},
        {"seed", m.seed},
        {"mode", lockstep ? "lockstep" : "realtime"},
        {"sim_time_s", t},
        {"end_reason", end_reason},
        {"agents", agents_json},
        {"dds",
         {{"agent_participants", agents.size()},
          {"telemetry_sent", telemetry_sent},
          {"tracker_sent", tracker_sent},
          {"samples_sent", samples_sent},
          {"commands_unknown_agent", commands.unknown_agent()},
          {"commands_nonfinite", commands.nonfinite_total()},
          {"controls_applied", controls_applied},
          {"controls_rejected", controls_rejected}}},
        {"faults_applied", faults_applied},
        {"server_crashes_signalled", crash_signals},
        {"resume",
         {{"resumed", replay != nullptr},
          {"replayed_steps", replay ? replay->last_step() : 0},
          {"replayed_commands", replayed_commands},
          {"republished_steps", republished_steps}}},
        {"timing",
         {{"wall_s", summary.wall_s},
          {"startup_s", startup_s},
          {"discovery_s", discovery_s},
          {"realtime_factor", t / std::max(1e-9, summary.wall_s)},
          {"realtime_factor_excluding_startup", t / std::max(1e-9, summary.wall_s - startup_s)}}}};
    std::ofstream f(opt.out_dir + "/sim_report.json");
    f << j.dump(2) << '\n';
  }
  return summary;
}

}  // namespace swima::sim
