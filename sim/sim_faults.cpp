#include "sim_faults.h"

namespace swima::sim {

void ApplyDueFaults(const mission::Mission& m, SimState& state) {
  const double t = state.t;
  while (state.next_fault < m.faults.size() && m.faults[state.next_fault].at_s <= t + 1e-9) {
    const mission::Fault& f = m.faults[state.next_fault++];
    ++state.counters.faults_applied;
    auto each = [&](auto&& fn) {
      if (f.agent) {
        if (*f.agent < state.agents.size()) fn(state.agents[*f.agent], *f.agent);
      } else {
        for (size_t i = 0; i < state.agents.size(); ++i) fn(state.agents[i], i);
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
          state.tracker.SetDropout(i, true);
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
        break;  // told to the server's owner at the end of the step (sim_resume.h)
    }
  }
}

void ExpireFaults(SimState& state) {
  for (size_t i = 0; i < state.agents.size(); ++i) {
    AgentSlot& a = state.agents[i];
    if (a.state.hung && state.t >= a.hang_until_s) a.state.hung = false;
    if (a.tracker_dropout_until_s >= 0 && state.t >= a.tracker_dropout_until_s) {
      state.tracker.SetDropout(i, false);
      a.tracker_dropout_until_s = -1;
    }
  }
}

}  // namespace swima::sim
