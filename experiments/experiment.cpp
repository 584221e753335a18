#include "experiment.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <stdexcept>

#include "geom/angle.h"
#include "sim/agent_coupling.h"

namespace swima::experiments {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

// Everything one run carries along.
struct Run {
  const AgentDef& def;
  world::Pond pond;
  world::BodyId body;
  AgentState agent;
  double t_s = 0;
  double dt_s;
  double sample_period_s;
  double next_sample_s = 0;
  std::vector<SeriesRow> series;
  double psi_boot_rad = 0;
  bool released = false;
  double release_t_s = 0;
  double distance_m = 0;
  double last_x = 0, last_y = 0;
  uint32_t command_seq = 0;
  uint64_t tick = 0;
  uint64_t ticks_per_physics;
  coupling::CouplingState coupling;

  Run(const AgentDef& d, const world::PondDef& pool, uint64_t seed, double sample_period)
      : def(d),
        pond(pool),
        agent(MakeAgentState(d, seed, AgentId{0})),
        dt_s(d.firmware.t_s),
        sample_period_s(sample_period),
        ticks_per_physics(coupling::TicksPerPhysicsStep(d)) {
    const geom::Vec2 c = Centre(pool.boundary);
    body = pond.AddSwimmer(c.x, c.y, 0.0);
    pond.SetHeld(body, true);  // held by tweezers until the firmware runs
    last_x = c.x;
    last_y = c.y;
  }

  static geom::Vec2 Centre(const geom::Polygon& p) {
    geom::Vec2 c;
    const double n = static_cast<double>(p.size());
    for (const auto& v : p) c = {c.x + v.x / n, c.y + v.y / n};
    return c;
  }

  void Command(double heading_rad, firmware::CommandMailbox& box) {
    box.fresh = true;
    box.seq = ++command_seq;
    box.heading_rad = heading_rad;
    box.enable = true;
  }

  // One firmware tick; every world::kPhysicsStepS a physics step with the tails' mean thrust
  // (sim/agent_coupling.h, the loop the swarm runs).
  void Tick(firmware::CommandMailbox box) {
    const world::BodyState bs = pond.State(body);
    const bool physics_due = coupling::TickAgent(def, ticks_per_physics, agent, coupling, box,
                                                 bs.yaw_rate_rad_s, pond, body);
    if (!released && firmware::FirmwareReport(agent.fw).mode == firmware::FirmwareMode::kRunning) {
      released = true;
      release_t_s = t_s;
      psi_boot_rad = bs.psi_rad;
      pond.SetHeld(body, false);
    }
    ++tick;
    t_s = static_cast<double>(tick) * dt_s;
    if (physics_due) pond.Step(world::kPhysicsStepS);
    const world::BodyState after = pond.State(body);
    distance_m += std::hypot(after.x_m - last_x, after.y_m - last_y);
    last_x = after.x_m;
    last_y = after.y_m;
    if (t_s + 1e-9 >= next_sample_s) {
      next_sample_s += sample_period_s;
      const auto fw = firmware::FirmwareReport(agent.fw);
      series.push_back({t_s, after.x_m, after.y_m, geom::WrapAngle(after.psi_rad - psi_boot_rad),
                        fw.psi_hat_rad, fw.psi_d_rad, fw.u1, fw.u2, agent.power.last_terminal_v,
                        agent.cell.soc, AgentHealthOf(agent)});
    }
  }

  double HeadingRel() const { return geom::WrapAngle(pond.State(body).psi_rad - psi_boot_rad); }
};

ExperimentResult Finish(const ExperimentOptions& opt, Run& run) {
  ExperimentResult r;
  r.name = opt.name;
  r.seed = opt.seed;
  r.series = std::move(run.series);
  return r;
}

ExperimentResult OpenLoopBattery(const ExperimentOptions& opt, const AgentDef& def,
                                 const world::PondDef& pool) {
  Run run(def, pool, opt.seed, opt.sample_period_s);
  const firmware::CommandMailbox none;
  // "Until the robot stopped functioning" (Sec. III-C), as an overhead camera sees it: the
  // first time its speed over the last window_s falls below half of its mean speed over
  // the first baseline_s of swimming (or, with --ideal-regulator, the cell's cut-off).
  constexpr double kWindowS = 30.0;
  constexpr double kBaselineS = 300.0;
  constexpr double kMaxS = 4.0 * 3600.0;
  constexpr double kTapDistanceM = 0.1;
  struct Snapshot {
    double t_s, distance_m, energy_j, soc;
  };
  std::vector<Snapshot> at_s;  // at each whole second after release
  Snapshot stop{-1, 0, 0, 1};
  double first_brownout_s = -1;
  const geom::Vec2 centre = Run::Centre(pool.boundary);
  uint32_t taps = 0;
  while (run.t_s < kMaxS) {
    run.Tick(none);
    if (run.agent.counters.brownouts > 0 && first_brownout_s < 0) first_brownout_s = run.t_s;
    // "we periodically adjusted the robot's trajectory by gently tapping its side with
    // forceps": near a wall, the experimenter turns it back towards the middle of the pool
    const world::BodyState bs = run.pond.State(run.body);
    if (geom::DistanceToBoundary({bs.x_m, bs.y_m}, pool.boundary) < kTapDistanceM &&
        std::fmod(run.t_s, 1.0) < run.dt_s) {
      run.pond.Turn(run.body, std::atan2(centre.y - bs.y_m, centre.x - bs.x_m));
      ++taps;
    }
    if (!run.released) continue;
    const double since = run.t_s - run.release_t_s;
    if (since >= static_cast<double>(at_s.size()))
      at_s.push_back({run.t_s, run.distance_m, run.agent.cell.energy_out_j, run.agent.cell.soc});
    const size_t n = at_s.size();
    const bool dead = def.power.ideal_regulator && !run.agent.power.mcu_powered;
    if (static_cast<double>(n) > kBaselineS + kWindowS) {
      const double baseline = at_s[static_cast<size_t>(kBaselineS)].distance_m / kBaselineS;
      const Snapshot& start = at_s[n - 1 - static_cast<size_t>(kWindowS)];
      const double recent = (at_s[n - 1].distance_m - start.distance_m) / kWindowS;
      if (recent < 0.5 * baseline) {
        stop = start;  // the window started when it was still swimming
        break;
      }
    }
    if (dead) {
      stop = at_s.back();
      break;
    }
  }
  if (stop.t_s < 0)
    stop = {run.t_s, run.distance_m, run.agent.cell.energy_out_j, run.agent.cell.soc};
  const double stop_s = stop.t_s;
  const double active_s = stop_s - run.release_t_s;
  const double energy_used_j = stop.energy_j;
  const double soc_stop = stop.soc;
  // the experimenters read the voltage after taking the robot out: relax with no load
  models::CellState rest = run.agent.cell;
  rest.soc = soc_stop;
  for (int i = 0; i < 120000; ++i) models::StepCell(def.cell, rest, 0.0, 0.0, 1e-3);
  const double resting_v = models::CellTerminalVoltage(def.cell, rest, 0.0, 0.0);
  ExperimentResult r = Finish(opt, run);
  const double dist = stop.distance_m;
  r.paper = {{"avg_speed_mm_s", 22.4},
             {"avg_power_mw", 87.0},
             {"runtime_min", 18.0},
             {"resting_voltage_at_stop_v", 3.7},
             {"energy_left_fraction", 0.5}};
  r.sim = {{"avg_speed_mm_s", 1e3 * dist / active_s},
           {"avg_power_mw", 1e3 * energy_used_j / stop_s},
           {"runtime_min", stop_s / 60.0},
           {"first_brownout_min", first_brownout_s / 60.0},
           {"resting_voltage_at_stop_v", resting_v},
           {"soc_at_stop", soc_stop},
           {"energy_left_fraction",
            models::CellEnergyJ(def.cell, 0.0, soc_stop) / models::CellEnergyJ(def.cell, 0.0, 1.0)},
           {"brownouts", run.agent.counters.brownouts},
           {"forceps_taps", taps},
           {"peak_wire_temperature_c",
            {run.agent.sma[0].peak_temperature_c, run.agent.sma[1].peak_temperature_c}}};
  return r;
}

ExperimentResult HeadingHold(const ExperimentOptions& opt, const AgentDef& def,
                             const world::PondDef& pool) {
  Run run(def, pool, opt.seed, opt.sample_period_s);
  constexpr double kTestS = 40.0;  // about the length of the paper's Fig. 4b paths
  firmware::CommandMailbox box;
  double sum_sq = 0;
  long n = 0;
  bool sent = false;
  while (!run.released || run.t_s - run.release_t_s < kTestS) {
    firmware::CommandMailbox tick_box;
    if (run.released && !sent) {
      run.Command(0.0, tick_box);
      sent = true;
    }
    run.Tick(tick_box);
    if (run.released) {
      const double e = run.HeadingRel();
      sum_sq += e * e;
      ++n;
    }
    if (run.t_s > 600) break;
  }
  (void)box;
  ExperimentResult r = Finish(opt, run);
  double dist = run.distance_m;
  r.paper = {{"rms_heading_error_deg", 6.5}};
  r.sim = {
      {"rms_heading_error_deg", std::sqrt(sum_sq / static_cast<double>(std::max(1L, n))) * kDeg},
      {"avg_speed_mm_s", 1e3 * dist / kTestS},
      {"duration_s", kTestS}};
  return r;
}

ExperimentResult Turn(const ExperimentOptions& opt, const AgentDef& def, const world::PondDef& pool,
                      double sign) {
  Run run(def, pool, opt.seed, opt.sample_period_s);
  constexpr double kHoldS = 5.0;  // swim straight, then the 90-degree reference step
  constexpr double kAfterS = 25.0;
  bool sent0 = false, sent1 = false;
  double t_step = -1, t10 = -1, t90 = -1;
  const double target = sign * std::numbers::pi / 2;
  while (!run.released || run.t_s - run.release_t_s < kHoldS + kAfterS) {
    firmware::CommandMailbox box;
    if (run.released && !sent0) {
      run.Command(0.0, box);
      sent0 = true;
    } else if (run.released && !sent1 && run.t_s - run.release_t_s >= kHoldS) {
      run.Command(target, box);
      sent1 = true;
      t_step = run.t_s;
    }
    run.Tick(box);
    if (sent1) {
      const double progress = run.HeadingRel() / target;  // 0 -> 1 over the turn
      if (t10 < 0 && progress >= 0.1) t10 = run.t_s;
      if (t90 < 0 && progress >= 0.9) t90 = run.t_s;
    }
    if (run.t_s > 600) break;
  }
  ExperimentResult r = Finish(opt, run);
  const double rate = (t10 >= 0 && t90 > t10) ? sign * 0.8 * 90.0 / (t90 - t10) : 0.0;
  r.paper = {{"turn_rate_deg_s", sign > 0 ? 11.3 : -14.0}};
  r.sim = {{"turn_rate_deg_s", rate},
           {"turn_rate_definition",
            "0.8 * 90 deg / (t90 - t10): mean yaw rate between 10 % and "
            "90 % of the 90-degree step, true heading, left positive"},
           {"t10_after_step_s", t10 - t_step},
           {"t90_after_step_s", t90 - t_step},
           {"final_heading_deg", run.HeadingRel() * kDeg}};
  return r;
}

}  // namespace

const std::vector<std::string>& ExperimentNames() {
  static const std::vector<std::string> names = {"open-loop-battery", "heading-hold", "turn-left",
                                                 "turn-right"};
  return names;
}

world::PondDef MakeExperimentPool(uint64_t seed) {
  world::PondDef pool;
  pool.boundary = {{0, 0}, {2.5, 0}, {2.5, 2.5}, {0, 2.5}};
  pool.seed = seed;
  return pool;
}

ExperimentResult RunExperiment(const ExperimentOptions& opt) {
  AgentDef def = MakeDefaultAgentDef();
  if (opt.capacity_mah > 0) def.cell.capacity_mah = opt.capacity_mah;
  def.power.ideal_regulator = opt.ideal_regulator;
  if (opt.name == "open-loop-battery") {
    def.firmware.mode = firmware::ControlMode::kOpenLoop;
    def.firmware.f_a_hz = 1.0;  // Sec. III-C: 1 Hz, 5 % duty, alternating
    def.firmware.open_loop_duty = 0.05;
  }
  FinalizeAgentDef(def);
  return RunExperiment(opt, def, MakeExperimentPool(opt.seed));
}

ExperimentResult RunExperiment(const ExperimentOptions& opt, const AgentDef& def,
                               const world::PondDef& pool) {
  if (opt.capacity_mah < 0 || !std::isfinite(opt.capacity_mah))
    throw std::invalid_argument("capacity must be a positive number of mAh");
  ValidateAgentDef(def);
  if (opt.name == "open-loop-battery") return OpenLoopBattery(opt, def, pool);
  if (opt.name == "heading-hold") return HeadingHold(opt, def, pool);
  if (opt.name == "turn-left") return Turn(opt, def, pool, +1.0);
  if (opt.name == "turn-right") return Turn(opt, def, pool, -1.0);
  std::string known;
  for (const auto& n : ExperimentNames()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown experiment '" + opt.name + "' (known: " + known + ")");
}

void WriteSeriesCsv(const ExperimentResult& r, const std::string& path) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  f << "t_s,x_m,y_m,psi_rad,psi_hat_rad,psi_d_rad,u1,u2,battery_v,soc,firmware_state\n";
  for (const auto& s : r.series)
    f << s.t_s << ',' << s.x_m << ',' << s.y_m << ',' << s.psi_rad << ',' << s.psi_hat_rad << ','
      << s.psi_d_rad << ',' << s.u1 << ',' << s.u2 << ',' << s.battery_v << ',' << s.soc << ','
      << AgentHealthName(s.state) << '\n';
  if (!f) throw std::runtime_error("error writing " + path);
}

}  // namespace swima::experiments
