#include "ui_state.h"

namespace swima::server {

UiAgents UiAgentsOf(const std::vector<AgentView>& agents) {
  UiAgents out;
  for (size_t i = 0; i < agents.size(); ++i) {
    const AgentView& a = agents[i];
    if (a.firmware_state != AgentHealth::kOff) ++out.alive;
    out.list.push_back({{"id", i},
                        {"battery_v", a.battery_v},
                        {"soc", a.soc},
                        {"firmware_state", AgentHealthName(a.firmware_state)},
                        {"heading_error_deg", a.heading_error_rad * 57.29577951308232},
                        {"x_m", a.x},
                        {"y_m", a.y}});
  }
  return out;
}

}  // namespace swima::server
