// Where each agent ended, for report.json (issue #14 item 6): agents[].final_state is
// retrieved (at its retrieval point, healthy, tails stopped by the server), stopped (healthy,
// elsewhere or still swimming when the run ended), lost (the server counted it lost, or it was
// switched off) or browned_out (its MCU in reset at the end, or the server stopped it for a
// brown-out: it rebooted, and sits with its tails off wherever it was); and
// survey.agents_retrieved counts the first kind.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace swima::cli {

// The guidance accepts the end of a path within its acceptance radius (one turning radius,
// 0.12 m, planner/guidance.h) and then stops the tails; the Swima glides on a few cm. An agent
// within 0.25 m of its retrieval point, a little over twice that radius, is where the operator
// picks it up.
inline constexpr double kRetrievalRadiusM = 0.25;

// firmware_state: util/agent_health.h's name of the agent's last health; brownouts: its count.
std::string FinalState(const std::string& firmware_state, unsigned brownouts, bool lost_by_server,
                       double distance_to_retrieval_m, bool swimming_at_end);

// Sets agents[i].final_state from the pond's agents[] (firmware_state, brownouts,
// distance_to_retrieval_m, swimming_at_end) and the server's survey.agents_lost_ids, and
// survey.agents_retrieved.
void AddFinalStates(nlohmann::json& report);

}  // namespace swima::cli
