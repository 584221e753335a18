// MissionServer's rt/swarm/mission_status: a sample once a simulated second on the step clock,
// one whenever the survey's phase changes, and a last one (done, end_reason) when the run ends.
// Lockstep runs publish the same samples every run: nothing here reads the wall clock.
#include <cmath>
#include <limits>
#include <string>

#include "mission_server.h"

namespace swima::server {
namespace {

// the pond's clock has one rounding of its step in it (0.1 s steps: 0.9999999999 for 1 s)
constexpr double kTimeSlackS = 1e-6;

uint32_t AgentsAlive(const std::vector<AgentView>& agents, uint64_t step) {
  uint32_t alive = 0;
  for (const SurveyAgentInput& a : SurveyInputs(agents, step)) alive += a.lost ? 0u : 1u;
  return alive;
}

// Why the pond ended the run, as sim_host.cpp (SimHost::Ended, Run) says it in report.json:
// the server asked for the end (survey complete), the time limit, no agent left alive (as the
// server sees them), or none of these (the pond was stopped).
std::string EndReason(const mission::EndConfig& end, bool end_requested, double t_s,
                      uint32_t alive) {
  if (end_requested) return "survey_complete";
  if (t_s >= end.max_time_s - kTimeSlackS) return "time_limit";
  if (end.when_batteries_empty && alive == 0) return "batteries_empty";
  return "stopped";
}

}  // namespace

void MissionServer::WriteStatus(double t_s, uint64_t step, const char* phase, bool done,
                                const std::string& end_reason) {
  dds::MissionStatus s{};
  s.time_s = t_s;
  s.phase = const_cast<char*>(phase);
  s.coverage_fraction = survey_.CoverageFraction();
  // the server has no truth to score its map against: report.json's map_nrmse is the cli's
  s.map_nrmse = std::numeric_limits<double>::quiet_NaN();
  s.agents_alive = AgentsAlive(st_.agents, step);
  s.agents_total = static_cast<uint32_t>(cfg_.n);
  s.done = done;
  s.end_reason = const_cast<char*>(end_reason.c_str());
  dds_.status_writer.Write(s);
  st_.status.phase = phase;
  ++st_.status.sent;
}

void MissionServer::SendStatus(uint64_t step, double t_s) {
  const char* phase = survey_.Phase();
  if (t_s < st_.status.next_s - kTimeSlackS && st_.status.phase == phase) return;
  WriteStatus(t_s, step, phase, false, "");
  st_.status.next_s = std::floor(t_s + kTimeSlackS) + 1.0;
}

void MissionServer::SendFinalStatus(bool pond_ended) {
  const uint64_t step = st_.summary.steps;
  const double t_s = st_.summary.sim_time_s;
  const std::string why =
      pond_ended ? EndReason(cfg_.m.end, st_.last_end_run, t_s, AgentsAlive(st_.agents, step))
                 : "stopped";
  WriteStatus(t_s, step, kPhaseDone, true, why);
}

}  // namespace swima::server
