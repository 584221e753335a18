// MissionServer and the web UI: the pond's state out, pause / resume / speed / kill back to
// the pond (as SimControl).
#include <nlohmann/json.hpp>
#include <string>

#include "mission_server.h"
#include "ui_state.h"

namespace swima::server {

void MissionServer::PublishState(double t_s) {
  UiAgents agents = UiAgentsOf(st_.agents);
  views_.ui->PublishState(
      {{"sim_time_s", t_s},
       {"paused", st_.ui_paused},
       {"realtime_factor", st_.realtime_factor},
       {"measured_realtime_factor",
        st_.pace.Factor() ? nlohmann::json(*st_.pace.Factor()) : nlohmann::json()},
       {"mode", cfg_.opt.lockstep ? "lockstep" : "realtime"},
       {"phase", "survey"},
       {"coverage_fraction", survey_.CoverageFraction()},
       {"agents_alive", agents.alive},
       {"agents_total", cfg_.n},
       {"agents", std::move(agents.list)}});
}

void MissionServer::ForwardUiCommands() {
  for (const auto& c : views_.ui->TakeCommands()) {
    dds::SimControl sc{};
    sc.seq = ++st_.control_seq;
    std::string cmd = c.command;
    sc.command = cmd.data();
    sc.agent_id = c.agent_id;
    sc.value = c.value;
    dds_.control_writer.Write(sc);
    if (c.command == "pause") st_.ui_paused = true;
    if (c.command == "resume") st_.ui_paused = false;
    if (c.command == "speed") st_.realtime_factor = c.value;
  }
}

}  // namespace swima::server
