// MissionServer and the web UI: the pond's state out, pause / resume / speed / kill back to
// the pond (as SimControl).
#include <nlohmann/json.hpp>
#include <string>

#include "mission_server.h"

namespace swima::server {

void MissionServer::PublishState(double t_s) {
  nlohmann::json list = nlohmann::json::array();
  uint32_t alive = 0;
  for (size_t i = 0; i < cfg_.n; ++i) {
    const AgentView& a = st_.agents[i];
    if (a.firmware_state != AgentHealth::kOff) ++alive;
    list.push_back({{"id", i},
                    {"battery_v", a.battery_v},
                    {"soc", a.soc},
                    {"firmware_state", AgentHealthName(a.firmware_state)},
                    {"heading_error_deg", a.heading_error_rad * 57.29577951308232},
                    {"x_m", a.x},
                    {"y_m", a.y}});
  }
  views_.ui->PublishState(
      {{"sim_time_s", t_s},
       {"paused", st_.ui_paused},
       {"realtime_factor", st_.realtime_factor},
       {"measured_realtime_factor",
        st_.pace.Factor() ? nlohmann::json(*st_.pace.Factor()) : nlohmann::json()},
       {"mode", cfg_.opt.lockstep ? "lockstep" : "realtime"},
       {"phase", "survey"},
       {"coverage_fraction", survey_.CoverageFraction()},
       {"agents_alive", alive},
       {"agents_total", cfg_.n},
       {"agents", list}});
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
