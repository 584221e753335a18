#include "sim_setup.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

#include "mission_setup.h"

namespace swima::sim {
namespace {

std::optional<dds::SecurityFiles> PondSecurity(const SimOptions& opt) {
  if (opt.security_dir.empty()) return std::nullopt;
  return dds::SecurityFilesFor(opt.security_dir, dds::SecurityRole::kPond);
}

SimClock::duration Seconds(double s) {
  return std::chrono::duration_cast<SimClock::duration>(std::chrono::duration<double>(s));
}

}  // namespace

// (created before any agent's: Cyclone checks the process's participants against its grant)
PondPorts::PondPorts(const SimOptions& opt, uint32_t agent_count)
    : participant(opt.domain_id, "swima-pond", PondSecurity(opt)),
      tracker_writer(participant, dds::qos::TrackerPose(agent_count)),
      clock_writer(participant),
      ack_reader(participant),
      control_reader(participant),
      commands(participant, agent_count) {
  ros_node = dds::MakeRosNodeIfAllowed(participant, "swima_pond");
}

SimConfig MakeSimConfig(const mission::Mission& m, const SimOptions& opt) {
  SimConfig c;
  c.mission = &m;
  c.options = opt;
  c.def = AgentDefFromMission(m);
  c.field = FieldFromMission(m);
  c.sensor = SensorFromMission(m);
  c.lockstep = opt.realtime_factor <= 0;
  c.dt_s = c.def.firmware.t_s;
  c.duration_s = opt.duration_s >= 0 ? opt.duration_s : m.end.max_time_s;
  c.ticks_per_step = static_cast<uint64_t>(std::llround(kControlStepS / c.dt_s));
  c.ticks_per_physics = coupling::TicksPerPhysicsStep(c.def);
  if (c.ticks_per_step % c.ticks_per_physics != 0)
    throw std::runtime_error("the firmware tick (" + std::to_string(c.dt_s) +
                             " s) must divide the physics step " +
                             std::to_string(world::kPhysicsStepS) + " s");
  c.physics_dt_s = static_cast<double>(c.ticks_per_physics) * c.dt_s;
  c.tracker_period_s = 1.0 / std::max(1e-3, TrackerFromMission(m).rate_hz);
  c.sample_period_s = 1.0 / std::max(1e-3, c.sensor.sample_rate_hz);
  return c;
}

void AddAgents(const SimConfig& config, const std::vector<mission::StartPose>& poses,
               SimState& state) {
  const SimOptions& opt = config.options;
  const uint64_t seed = config.mission->seed;
  for (size_t i = 0; i < poses.size(); ++i) {
    AgentSlot& a = state.agents[i];
    const auto id = static_cast<uint32_t>(i);
    a.state = MakeAgentState(config.def, seed, AgentId{id});
    a.body =
        state.pond.AddSwimmer(poses[i].position_m.x, poses[i].position_m.y, poses[i].heading_rad);
    std::optional<dds::SecurityFiles> agent_security;
    if (!opt.security_dir.empty())
      agent_security = dds::SecurityFilesFor(opt.security_dir, dds::SecurityRole::kAgent, id);
    a.node = std::make_unique<AgentNode>(opt.domain_id, id, agent_security);
    a.sensor_rng.Seed(util::StreamSeed(seed, id, 4));
    a.last_x = poses[i].position_m.x;
    a.last_y = poses[i].position_m.y;
    const auto& retrieval = config.mission->survey.retrieval_point_m;
    a.retrieval_x_m = retrieval ? retrieval->x : poses[i].position_m.x;
    a.retrieval_y_m = retrieval ? retrieval->y : poses[i].position_m.y;
  }
}

void AwaitServerDiscovery(const SimConfig& config, const PondPorts& ports, const SimState& state,
                          const std::atomic<bool>& stop) {
  const SimOptions& opt = config.options;
  const auto deadline = SimClock::now() + Seconds(opt.server_timeout_s);
  for (;;) {
    bool all = ports.clock_writer.MatchedSubscriptions() > 0 &&
               ports.tracker_writer.MatchedSubscriptions() > 0 &&
               ports.ack_reader.MatchedPublications() > 0 && ports.commands.MatchedWithServer();
    for (const auto& a : state.agents) all = all && a.node->MatchedWithServer();
    if (all || stop.load()) return;
    if (SimClock::now() > deadline)
      throw std::runtime_error("lockstep: no mission server matched on DDS domain " +
                               std::to_string(opt.domain_id) + " within " +
                               std::to_string(opt.server_timeout_s) +
                               " s (start 'swarm server', or use --free-run)");
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

void AwaitServerReady(const SimConfig& config, PondPorts& ports, const std::atomic<bool>& stop) {
  const double timeout_s = config.options.ready_timeout_s;
  const auto wait_start = SimClock::now();
  for (bool ready = false; !ready && !stop.load();) {
    for (const auto& s : ports.ack_reader.Take())
      if (s.valid() && s.data().participant_id == 0 && s.data().step == 0) ready = true;
    if (ready) break;
    if (SimClock::now() - wait_start > std::chrono::duration<double>(timeout_s))
      throw std::runtime_error(
          "lockstep: the mission server matched but sent no ready StepAck "
          "(step 0) within " +
          std::to_string(timeout_s) + " s (is it still planning?)");
    ports.ack_reader.WaitForData(std::chrono::milliseconds(50));
  }
}

}  // namespace swima::sim
