#include "survey_pass.h"

#include <cstdio>

namespace swima::cli {
namespace {

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// an agents[] counter summed over every agent; -1 when no agent reports it
double AgentSum(const nlohmann::json& report, const char* key) {
  const nlohmann::json agents = report.value("agents", nlohmann::json::array());
  double sum = 0;
  bool any = false;
  for (const auto& a : agents) {
    if (!a.contains(key) || !a[key].is_number()) continue;
    sum += a[key].get<double>();
    any = true;
  }
  return any ? sum : -1;
}

const nlohmann::json* SurveyFigure(const nlohmann::json& survey, const char* key,
                                   std::vector<std::string>& why) {
  if (survey.contains(key) && survey[key].is_number()) return &survey[key];
  why.push_back(std::string("no survey.") + key + " in report.json");
  return nullptr;
}

// every source active at the run's end within the distance of some estimate
void CheckSources(const nlohmann::json& survey, double max_error_m, std::vector<std::string>& why) {
  if (!survey.contains("source_errors_m") || !survey["source_errors_m"].is_array()) {
    why.push_back("no survey.source_errors_m in report.json");
    return;
  }
  const nlohmann::json& errors = survey["source_errors_m"];
  const nlohmann::json active = survey.value("sources_active_at_end", nlohmann::json::array());
  for (size_t i = 0; i < errors.size(); ++i) {
    if (i < active.size() && active[i].is_boolean() && !active[i].get<bool>()) continue;
    // no estimate at all: the report holds null (infinity does not fit in JSON)
    if (!errors[i].is_number()) {
      why.push_back("source " + std::to_string(i) + " not located");
    } else if (errors[i].get<double>() > max_error_m) {
      why.push_back("source " + std::to_string(i) + " " + Num(errors[i].get<double>()) +
                    " m from the nearest estimate (> " + Num(max_error_m) + ")");
    }
  }
}

void CheckAgents(const nlohmann::json& report, std::vector<std::string>& why) {
  struct Counter {
    const char* key;
    const char* what;
  };
  for (const Counter& c :
       {Counter{"obstacle_contacts", "obstacle contacts"},
        Counter{"wall_contacts", "wall contacts"}, Counter{"brownouts", "brown-outs"}}) {
    const double n = AgentSum(report, c.key);
    if (n < 0)
      why.push_back(std::string("no agents[].") + c.key + " in report.json");
    else if (n > 0)
      why.push_back(Num(n) + " " + c.what);
  }
}

}  // namespace

std::vector<std::string> SurveyRunFailures(const nlohmann::json& report,
                                           const SurveyPassLimits& limits) {
  std::vector<std::string> why;
  const std::string end = report.value("end_reason", std::string());
  if (end != "survey_complete")
    why.push_back("ended " + (end.empty() ? std::string("without an end_reason") : end) +
                  ", not survey_complete");
  const nlohmann::json survey = report.value("survey", nlohmann::json::object());
  if (const auto* c = SurveyFigure(survey, "coverage_fraction", why);
      c && c->get<double>() < limits.min_coverage_fraction)
    why.push_back("coverage " + Num(c->get<double>()) + " < " + Num(limits.min_coverage_fraction));
  if (const auto* e = SurveyFigure(survey, "map_nrmse", why);
      e && e->get<double>() > limits.max_map_nrmse)
    why.push_back("map NRMSE " + Num(e->get<double>()) + " > " + Num(limits.max_map_nrmse));
  CheckSources(survey, limits.max_source_error_m, why);
  CheckAgents(report, why);
  if (const auto* lost = SurveyFigure(survey, "agents_lost", why); lost && lost->get<double>() > 0)
    why.push_back(Num(lost->get<double>()) + " agents lost");
  const size_t agents = report.value("agents", nlohmann::json::array()).size();
  if (const auto* got = SurveyFigure(survey, "agents_retrieved", why);
      got && got->get<double>() < static_cast<double>(agents))
    why.push_back(Num(got->get<double>()) + " of " + std::to_string(agents) + " agents retrieved");
  return why;
}

}  // namespace swima::cli
