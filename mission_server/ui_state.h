// The agents as the web UI's state shows them (GET /api/state's "agents", web_ui_static/
// README.md): for the live server's PublishState and a replay's.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

#include "inputs.h"

namespace swima::server {

struct UiAgents {
  nlohmann::json list = nlohmann::json::array();  // id, battery_v, soc, firmware_state, ...
  uint32_t alive = 0;                             // agents whose firmware is not off
};

UiAgents UiAgentsOf(const std::vector<AgentView>& agents);

}  // namespace swima::server
