// The survey's pass rule (issue #14, "Done means"), in one place: a run passes when it ends
// survey_complete, covers >= 95 % of the region, maps the field within 0.15 normalised RMSE of
// the truth at the run's end, finds every source active at the end within 0.15 m, never
// touches an obstacle or the wall, never browns out, loses no agent and retrieves every agent.
//
//   const std::vector<std::string> why = SurveyRunFailures(report);   // report.json
//   if (why.empty()) ...passed...
//
// A sweep file asks for it with `pass: survey` (docs/sweeps.md).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace swima::cli {

// The thresholds of issue #14's definition of done.
struct SurveyPassLimits {
  double min_coverage_fraction = 0.95;
  double max_map_nrmse = 0.15;
  double max_source_error_m = 0.15;
};

// Why the run does not pass, one line per failed criterion (empty: it passes). A figure the
// report lacks fails its criterion ("no survey.map_nrmse in report.json").
std::vector<std::string> SurveyRunFailures(const nlohmann::json& report,
                                           const SurveyPassLimits& limits = {});

}  // namespace swima::cli
