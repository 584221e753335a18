#include "sim_host.h"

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

#include "agent_node.h"
#include "mission/placement.h"
#include "mission_setup.h"

namespace swima::sim {
namespace {

using Clock = std::chrono::steady_clock;

struct AgentSlot {
  AgentState state;
  world::BodyId body;
  std::unique_ptr<AgentNode> node;
  firmware::CommandMailbox pending;  // arrived, not yet ticked
  world::SensorState sensor;
  models::Rng sensor_rng;
  uint32_t telemetry_seq = 0;
  uint32_t sample_seq = 0;
  double next_sample_s = 0;
  double distance_m = 0;
  double last_x = 0, last_y = 0;
  uint32_t last_command_step = 0;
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
  dds::Participant pond_participant(opt.domain_id, "swima-pond");
  dds::Writer<dds::TrackerPose> tracker_writer(pond_participant);
  dds::Writer<dds::Clock> clock_writer(pond_participant);
  dds::Reader<dds::StepAck> ack_reader(pond_participant);
  dds::Reader<dds::SimControl> control_reader(pond_participant);

  std::vector<AgentSlot> agents(poses.size());
  for (size_t i = 0; i < poses.size(); ++i) {
    AgentSlot& a = agents[i];
    const auto id = static_cast<uint32_t>(i);
    a.state = MakeAgentState(def, m.seed, AgentId{id});
    a.body = pond.AddSwimmer(poses[i].position_m.x, poses[i].position_m.y, poses[i].heading_rad);
    a.node = std::make_unique<AgentNode>(opt.domain_id, id, static_cast<uint32_t>(poses.size()));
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
                 tracker_writer.MatchedSubscriptions() > 0 && ack_reader.MatchedPublications() > 0;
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
  const double startup_s = std::chrono::duration<double>(Clock::now() - wall_start).count();

  const double dt = def.firmware.t_s;
  const double duration = opt.duration_s >= 0 ? opt.duration_s : m.end.max_time_s;
  const auto ticks_per_step = static_cast<uint64_t>(std::llround(kControlStepS / dt));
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
      const std::string cmd = c.data().command ? c.data().command : "";
      const double v = c.data().value;
      if (cmd == "pause" && !lockstep) {
        paused = true;
      } else if (cmd == "resume" && !lockstep) {
        if (paused) {
          wall_anchor = Clock::now();
          t_anchor = t;
        }
        paused = false;
      } else if (cmd == "speed" && !lockstep && std::isfinite(v) && v > 0 && v <= 1e6) {
        wall_anchor = Clock::now();
        t_anchor = t;
        factor = v;
      } else if (cmd == "end") {
        end_requested = true;
      } else if (cmd == "kill" && c.data().agent_id < agents.size()) {
        agents[c.data().agent_id].state.off = true;
      } else {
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
    // --- one control step of physics and firmware ticks
    for (uint64_t k = 0; k < ticks_per_step; ++k) {
      ApplyFaults(m, next_fault, t, agents, tracker, faults_applied);
      const bool poll = (tick % 10) == 0;  // the radio mailbox is checked every 10 ms
      for (size_t i = 0; i < agents.size(); ++i) {
        AgentSlot& a = agents[i];
        if (a.state.hung && t >= a.hang_until_s) a.state.hung = false;
        if (a.tracker_dropout_until_s >= 0 && t >= a.tracker_dropout_until_s) {
          tracker.SetDropout(i, false);
          a.tracker_dropout_until_s = -1;
        }
        if (poll && !lockstep) {
          firmware::CommandMailbox box;
          a.node->PollCommands(box);
          if (box.fresh && !LinkDown(a, t, link_rng)) a.pending = box;
        }
        const world::BodyState bs = pond.State(a.body);
        AgentTickInput in;
        in.yaw_rate_rad_s = bs.yaw_rate_rad_s;
        in.command = a.pending;
        a.pending.fresh = false;
        AgentTickOutput out;
        AgentTick(def, a.state, in, out);
        pond.SetThrust(a.body, out.thrust_n[0], out.thrust_n[1]);
      }
      pond.Step(dt);
      ++tick;
      t = static_cast<double>(tick) * dt;
      const bool measure = t + 1e-9 >= next_tracker_s;
      if (measure) next_tracker_s += tracker_period;
      for (size_t i = 0; i < agents.size(); ++i) {
        AgentSlot& a = agents[i];
        const world::BodyState bs = pond.State(a.body);
        a.distance_m += std::hypot(bs.x_m - a.last_x, bs.y_m - a.last_y);
        a.last_x = bs.x_m;
        a.last_y = bs.y_m;
        if (measure) tracker.Measure(i, t, bs.x_m, bs.y_m, bs.psi_rad);
        const double c = world::Concentration(field, bs.x_m, bs.y_m, t);
        const double reading = world::StepSensor(sensor, a.sensor, c, dt, a.sensor_rng);
        if (t + 1e-9 >= a.next_sample_s) {
          a.next_sample_s += sample_period;
          if (a.state.power.mcu_powered && !a.state.off &&
              a.state.fw.mode != firmware::FirmwareMode::kBooting) {
            dds::PollutionSample s{};
            s.agent_id = static_cast<uint32_t>(i);
            s.seq = ++a.sample_seq;
            s.time_s = t;
            s.reading = reading;
            a.queued_samples.push_back(s);  // kept on board until the link carries it
          }
          if (!a.queued_samples.empty() && t >= a.link_down_until_s) {
            for (const auto& q : a.queued_samples) a.node->PublishSample(q);
            samples_sent += a.queued_samples.size();
            a.queued_samples.clear();
          }
        }
      }
      if (!lockstep && (tick % 10) == 0) {  // pace to the wall clock
        const auto due = wall_anchor + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>((t - t_anchor) / factor));
        std::this_thread::sleep_until(due);
      }
    }
    ++step;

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
        tracker_writer.Write(tp);
        ++tracker_sent;
        ++poses_published;
      }
      if (LinkDown(a, t, link_rng)) continue;  // the radio link is down: no telemetry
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
          a.state.fw.counters.commands_rejected + a.node->counters().rejected_nonfinite;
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
        a.node->PublishTelemetry(*out);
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
    clock_writer.Write(ck);
    handle_controls();
    while (paused && !stop.load()) {  // real time only: hold the clock, keep listening
      control_reader.WaitForData(std::chrono::milliseconds(50));
      handle_controls();
    }

    // --- lockstep: the server acknowledges the step, and every live agent has its command
    if (lockstep && opt.wait_for_server) {
      const auto wait_start = Clock::now();
      bool acked = false;
      while (!acked) {
        for (const auto& s : ack_reader.Take())
          if (s.valid() && s.data().step >= step) {
            acked = true;
            if (s.data().end_run) end_requested = true;
          }
        if (acked) break;
        if (stop.load()) break;
        if (Clock::now() - wait_start > std::chrono::duration<double>(opt.server_timeout_s))
          throw std::runtime_error("lockstep: no StepAck from the mission server for step " +
                                   std::to_string(step) + " within " +
                                   std::to_string(opt.server_timeout_s) + " s");
        ack_reader.WaitForData(std::chrono::milliseconds(50));
      }
      // the ack follows the commands; give each agent's reader the time to have them
      const auto cmd_start = Clock::now();
      for (auto& a : agents) {
        if (a.state.off || t < a.link_down_until_s) continue;
        while (a.node->PollCommands(a.pending) < step &&
               Clock::now() - cmd_start < std::chrono::seconds(5))
          std::this_thread::sleep_for(std::chrono::microseconds(200));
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
      agents_json.push_back({{"id", i},
                             {"distance_m", a.distance_m},
                             {"energy_j", a.state.cell.energy_out_j},
                             {"brownouts", a.state.counters.brownouts},
                             {"final_state", AgentHealthName(AgentHealthOf(a.state))},
                             {"final_soc", a.state.cell.soc},
                             {"obstacle_contacts", pond.ObstacleContacts(a.body)},
                             {"wall_contacts", pond.WallContacts(a.body)},
                             {"commands_received", a.node->counters().received},
                             {"commands_rejected", a.state.fw.counters.commands_rejected +
                                                       a.node->counters().rejected_nonfinite},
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
          {"commands_unknown_agent",
           agents.empty() ? 0u : agents[0].node->counters().unknown_agent},
          {"commands_nonfinite",
           [&] {
             uint64_t k = 0;
             for (const auto& a : agents) k += a.node->counters().rejected_nonfinite;
             return k;
           }()},
          {"controls_applied", controls_applied},
          {"controls_rejected", controls_rejected}}},
        {"faults_applied", faults_applied},
        {"timing",
         {{"wall_s", summary.wall_s},
          {"startup_s", startup_s},
          {"realtime_factor", t / std::max(1e-9, summary.wall_s)},
          {"realtime_factor_excluding_startup", t / std::max(1e-9, summary.wall_s - startup_s)}}}};
    std::ofstream f(opt.out_dir + "/sim_report.json");
    f << j.dump(2) << '\n';
  }
  return summary;
}

}  // namespace swima::sim
