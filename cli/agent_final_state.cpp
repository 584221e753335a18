#include "agent_final_state.h"

#include <set>

namespace swima::cli {

std::string FinalState(const std::string& firmware_state, unsigned brownouts, bool lost_by_server,
                       double distance_to_retrieval_m, bool swimming_at_end) {
  // the server stops an agent that browned out (mission_server/inputs.h): lost to a brown-out
  if (firmware_state == "browned_out" || (lost_by_server && brownouts > 0)) return "browned_out";
  if (lost_by_server || firmware_state == "off") return "lost";
  return distance_to_retrieval_m <= kRetrievalRadiusM && !swimming_at_end ? "retrieved" : "stopped";
}

void AddFinalStates(nlohmann::json& report) {
  std::set<std::size_t> lost;
  if (report.contains("survey"))
    for (const auto& id : report["survey"].value("agents_lost_ids", nlohmann::json::array()))
      if (id.is_number_integer() && id.get<long long>() >= 0) lost.insert(id.get<std::size_t>());
  if (!report.contains("agents") || !report["agents"].is_array()) return;
  std::size_t retrieved = 0;
  for (std::size_t i = 0; i < report["agents"].size(); ++i) {
    nlohmann::json& a = report["agents"][i];
    const std::string state = FinalState(
        a.value("firmware_state", std::string()), a.value("brownouts", 0u), lost.count(i) > 0,
        a.value("distance_to_retrieval_m", 1e300), a.value("swimming_at_end", true));
    a["final_state"] = state;
    retrieved += state == "retrieved" ? 1 : 0;
  }
  report["survey"]["agents_retrieved"] = retrieved;
}

}  // namespace swima::cli
