#include "survey_setup.h"

#include <cstdint>

namespace swima::server {

planner::PondDef SurveyPondDef(const mission::Mission& m) {
  planner::PondDef pd;
  pd.boundary = m.pond.boundary;
  pd.clearance_m = kPlanClearanceM;
  for (const auto& ob : m.pond.obstacles) pd.obstacles.push_back(ob.polygon);
  return pd;
}

planner::PlannerConfig SurveyPlannerConfig(const mission::Mission& m, unsigned threads) {
  planner::PlannerConfig cfg = planner::MakeDefaultPlannerConfig();
  cfg.seed = m.seed;
  cfg.threads = threads;
  cfg.transit.output_step_m = 0.05;  // path points 5 cm apart: 1/5 of the 0.24 m lookahead
  cfg.time_limit_s = m.survey.plan_time_limit_s;
  return cfg;
}

planner::SurveyDef SurveyDefOf(const mission::Mission& m) {
  planner::SurveyDef survey;
  survey.region = m.survey.region;
  survey.swath_m = m.survey.swath_m;
  if (m.survey.retrieval_point_m)
    survey.retrieval = geom::Pose2{m.survey.retrieval_point_m->x, m.survey.retrieval_point_m->y, 0};
  return survey;
}

std::vector<planner::AgentSpec> SurveyAgentSpecs(const mission::Mission& m,
                                                 const std::vector<mission::StartPose>& starts,
                                                 const planner::SurveyDef& survey) {
  const double capacity_scale = m.agents.battery_capacity_mah / 14.0;
  const double range_m =
      kClosedLoopEnduranceS * capacity_scale * kSpeedMS * (1.0 - m.survey.reserve_fraction);
  std::vector<planner::AgentSpec> specs;
  specs.reserve(starts.size());
  for (size_t i = 0; i < starts.size(); ++i) {
    planner::AgentSpec a;
    a.id = static_cast<uint32_t>(i);
    a.start = {starts[i].position_m.x, starts[i].position_m.y, starts[i].heading_rad};
    a.range_m = range_m;
    a.turning_radius_m = kTurningRadiusM;
    if (!survey.retrieval) a.retrieval = a.start;
    specs.push_back(a);
  }
  return specs;
}

}  // namespace swima::server
