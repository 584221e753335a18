#include "sim_report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace swima::sim {

std::ofstream OpenTelemetryCsv(const std::string& out_dir) {
  std::filesystem::create_directories(out_dir);
  std::ofstream csv(out_dir + "/telemetry.csv");
  if (!csv) throw std::runtime_error("cannot write " + out_dir + "/telemetry.csv");
  csv << "agent_id,seq,time_s,psi_hat_rad,psi_dot_hat_rad_s,psi_d_rad,u1,u2,battery_v,"
         "soc,firmware_state,brownouts,commands_rejected\n";
  return csv;
}

void WriteTelemetryRow(std::ostream& csv, const dds::AgentTelemetry& tm, AgentHealth health) {
  csv << tm.agent_id << ',' << tm.seq << ',' << tm.time_s << ',' << tm.psi_hat_rad << ','
      << tm.psi_dot_hat_rad_s << ',' << tm.psi_d_rad << ',' << tm.u1 << ',' << tm.u2 << ','
      << tm.battery_v << ',' << tm.soc << ',' << AgentHealthName(health) << ',' << tm.brownouts
      << ',' << tm.commands_rejected << '\n';
}

namespace {

nlohmann::json AgentsJson(const SimState& state, const CommandRouter& commands,
                          const CommandReplay* replay) {
  nlohmann::json agents = nlohmann::json::array();
  for (size_t i = 0; i < state.agents.size(); ++i) {
    const AgentSlot& a = state.agents[i];
    const AgentCommandCounters& c = commands.counters(static_cast<uint32_t>(i));
    agents.push_back({{"id", i},
                      {"distance_m", a.distance_m},
                      {"energy_j", a.state.cell.energy_out_j},
                      {"brownouts", a.state.counters.brownouts},
                      {"firmware_state", AgentHealthName(AgentHealthOf(a.state))},
                      {"final_soc", a.state.cell.soc},
                      {"obstacle_contacts", state.pond.ObstacleContacts(a.body)},
                      {"wall_contacts", state.pond.WallContacts(a.body)},
                      {"commands_received", c.received + (replay ? replay->last_step() : 0)},
                      {"commands_rejected", firmware::FirmwareReport(a.state.fw).commands_rejected +
                                                c.rejected_nonfinite},
                      {"samples_sent", a.sample_seq},
                      {"distance_to_retrieval_m",
                       std::hypot(a.last_x - a.retrieval_x_m, a.last_y - a.retrieval_y_m)},
                      {"time_stalled_s", a.stall.stalled_s},
                      {"swimming_at_end", Swimming(a.state)}});
  }
  return agents;
}

}  // namespace

void WriteSimReport(const SimConfig& config, const SimState& state, const CommandRouter& commands,
                    const CommandReplay* replay, const SimSummary& summary,
                    const SimStartup& startup) {
  const SimCounters& n = state.counters;
  const double t = state.t;
  nlohmann::json j = {{"mission", config.mission->name},
                      {"seed", config.mission->seed},
                      {"mode", config.lockstep ? "lockstep" : "realtime"},
                      {"sim_time_s", t},
                      {"end_reason", state.end_reason},
                      {"agents", AgentsJson(state, commands, replay)},
                      {"dds",
                       {{"agent_participants", state.agents.size()},
                        {"telemetry_sent", n.telemetry_sent},
                        {"tracker_sent", n.tracker_sent},
                        {"samples_sent", n.samples_sent},
                        {"commands_unknown_agent", commands.unknown_agent()},
                        {"commands_nonfinite", commands.nonfinite_total()},
                        {"controls_applied", n.controls_applied},
                        {"controls_rejected", n.controls_rejected}}},
                      {"faults_applied", n.faults_applied},
                      {"server_crashes_signalled", n.crash_signals},
                      {"resume",
                       {{"resumed", replay != nullptr},
                        {"replayed_steps", replay ? replay->last_step() : 0},
                        {"replayed_commands", n.replayed_commands},
                        {"republished_steps", n.republished_steps}}},
                      {"timing",
                       {{"wall_s", summary.wall_s},
                        {"threads", summary.threads},
                        {"startup_s", startup.startup_s},
                        {"discovery_s", startup.discovery_s},
                        {"realtime_factor", t / std::max(1e-9, summary.wall_s)},
                        {"realtime_factor_excluding_startup",
                         t / std::max(1e-9, summary.wall_s - startup.startup_s)}}}};
  std::ofstream f(config.options.out_dir + "/sim_report.json");
  f << j.dump(2) << '\n';
}

}  // namespace swima::sim
