#include "sim_faults.h"

#include <type_traits>
#include <variant>

namespace swima::sim {
namespace {

// What one fault does to the agents it names (or every agent), kind by kind.
struct AgentFaultEffect {
  SimState& state;
  double t;

  void operator()(AgentSlot& a, size_t, const mission::Kill&) const { a.state.off = true; }
  void operator()(AgentSlot& a, size_t, const mission::Brownout& f) const {
    a.state.forced_reset_until_s = t + f.duration_s;
  }
  void operator()(AgentSlot& a, size_t, const mission::WireBurnout& f) const {
    a.state.sma[f.tail == 2 ? 1 : 0].burnt = true;
  }
  void operator()(AgentSlot& a, size_t, const mission::FirmwareHang& f) const {
    a.state.hung = true;
    a.hang_until_s = t + f.duration_s;
  }
  void operator()(AgentSlot& a, size_t i, const mission::TrackerDropout& f) const {
    state.tracker.SetDropout(i, true);
    a.tracker_dropout_until_s = t + f.duration_s;
  }
  void operator()(AgentSlot& a, size_t, const mission::DdsLoss& f) const {
    a.link_down_until_s = t + f.duration_s;
    a.link_loss_fraction = f.loss_fraction;
  }
  // the agent's telemetry arrives delay_s late
  void operator()(AgentSlot& a, size_t, const mission::DdsDelay& f) const {
    a.delay_s = f.delay_s;
    a.delay_until_s = t + f.duration_s;
  }
};

}  // namespace

void ApplyDueFaults(const mission::Mission& m, SimState& state, const ServerCrashEdge& crash) {
  const double t = state.t;
  while (state.next_fault < m.faults.size() && m.faults[state.next_fault].at_s <= t + 1e-9) {
    const size_t index = state.next_fault++;
    const mission::Fault& f = m.faults[index];
    ++state.counters.faults_applied;
    std::visit(
        [&](const auto& effect) {
          using Effect = std::decay_t<decltype(effect)>;
          if constexpr (std::is_same_v<Effect, mission::ServerCrash>) {
            if (crash)
              crash(index, f.at_s, effect);  // the server is not the pond's: tell its owner
          } else {
            const AgentFaultEffect apply{state, t};
            if (f.agent) {
              if (*f.agent < state.agents.size()) apply(state.agents[*f.agent], *f.agent, effect);
            } else {
              for (size_t i = 0; i < state.agents.size(); ++i) apply(state.agents[i], i, effect);
            }
          }
        },
        f.effect);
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
