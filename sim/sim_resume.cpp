#include "sim_resume.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "missionlog/mission_log.h"

namespace swima::sim {

void OnServerCrash(const SimConfig& config, SimState& state, const CommandReplay* replay,
                   const ServerOwnerNotifier& notify, size_t fault_index, double at_s,
                   const mission::ServerCrash& crash) {
  if (replay && at_s <= replay->last_time_s() + kControlStepS + 1e-9) return;
  ResumeState& r = state.resume;
  if (std::isfinite(crash.restart_after_s))
    r.crash_grace_s = std::max(crash.restart_after_s, missionlog::kDeadServerLeaseS) +
                      config.options.server_timeout_s;
  ++state.counters.crash_signals;
  if (notify) {
    r.hold_samples_until =
        SimClock::now() + std::chrono::duration_cast<SimClock::duration>(
                              std::chrono::duration<double>(missionlog::kDeadServerLeaseS));
    r.hold_samples = true;
    notify(fault_index);
  }
}

void ReplayCommands(const CommandReplay& replay, SimState& state) {
  for (size_t i = 0; i < state.agents.size(); ++i) {
    AgentSlot& a = state.agents[i];
    if (a.state.off || state.t < a.link_down_until_s) continue;
    a.pending = replay.Command(state.step, static_cast<uint32_t>(i));
    ++state.counters.replayed_commands;
  }
  if (replay.EndRun(state.step)) state.end_requested = true;
}

bool AwaitStepAck(const SimConfig& config, SimState& state, PondPorts& ports,
                  const std::atomic<bool>& stop) {
  const double timeout_s = config.options.server_timeout_s + state.resume.crash_grace_s;
  const uint64_t step = state.step;
  const auto wait_start = SimClock::now();
  for (;;) {
    bool acked = false;
    for (const auto& s : ports.ack_reader.Take()) {
      if (!s.valid()) continue;
      if (s.data().participant_id == missionlog::kRepublishRequestId) {
        // a resumed server has steps 1..L: this step again (its repeats are ignored there)
        if (s.data().step + 1 != step && s.data().step != step) continue;
        const ResumeState& r = state.resume;
        for (const auto& tp : r.step_poses) ports.tracker_writer.Write(tp);
        for (const auto& [i, tm] : r.step_telemetry) state.agents[i].node->PublishTelemetry(tm);
        ports.clock_writer.Write(r.step_clock);
        ++state.counters.republished_steps;
      } else if (s.data().step >= step) {
        acked = true;
        if (s.data().end_run) state.end_requested = true;
      }
    }
    if (acked) return true;
    if (stop.load()) return false;
    if (SimClock::now() - wait_start > std::chrono::duration<double>(timeout_s))
      throw std::runtime_error("lockstep: no StepAck from the mission server for step " +
                               std::to_string(step) + " within " + std::to_string(timeout_s) +
                               " s");
    ports.ack_reader.WaitForData(std::chrono::milliseconds(50));
  }
}

}  // namespace swima::sim
