#include "survey_setup.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "energy_estimator.h"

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

std::vector<geom::Pose2> RetrievalSlots(const planner::PondSnapshot& pond, geom::Vec2 point,
                                        geom::Vec2 region_centroid, size_t n) {
  struct Slot {
    double distance_m;
    geom::Vec2 p;
  };
  std::vector<Slot> free;
  const int k = static_cast<int>(std::ceil(kMaxSlotRadiusM / kSlotSpacingM));
  const double row_m = kSlotSpacingM * std::sqrt(3.0) / 2.0;
  for (int r = -k; r <= k; ++r)
    for (int c = -k; c <= k; ++c) {
      const geom::Vec2 p{point.x + (c + 0.5 * (r & 1)) * kSlotSpacingM, point.y + r * row_m};
      const double d = geom::Distance(p, point);
      if (d <= kMaxSlotRadiusM && pond.IsFree(p)) free.push_back({d, p});
    }
  std::stable_sort(free.begin(), free.end(),
                   [](const Slot& a, const Slot& b) { return a.distance_m < b.distance_m; });
  std::vector<geom::Pose2> slots;
  for (size_t i = 0; i < free.size() && i < n; ++i) {
    const geom::Vec2 away = free[i].p - region_centroid;
    slots.push_back({free[i].p.x, free[i].p.y, std::atan2(away.y, away.x)});
  }
  return slots;
}

std::vector<planner::AgentSpec> SurveyAgentSpecs(const mission::Mission& m,
                                                 const std::vector<mission::StartPose>& starts,
                                                 const planner::PondSnapshot& pond) {
  std::vector<geom::Pose2> slots;
  if (m.survey.retrieval_point_m)
    slots = RetrievalSlots(pond, *m.survey.retrieval_point_m, geom::Centroid(m.survey.region),
                           starts.size());
  const double range_m = EnergyPredict(EnergyPriorOf(m), EnergyEstimate{}).full_range_m *
                         (1.0 - m.survey.reserve_fraction);
  std::vector<planner::AgentSpec> specs;
  specs.reserve(starts.size());
  for (size_t i = 0; i < starts.size(); ++i) {
    planner::AgentSpec a;
    a.id = static_cast<uint32_t>(i);
    a.start = {starts[i].position_m.x, starts[i].position_m.y, starts[i].heading_rad};
    a.range_m = range_m;
    a.turning_radius_m = kTurningRadiusM;
    a.retrieval = i < slots.size() ? slots[i] : a.start;
    specs.push_back(a);
  }
  return specs;
}

}  // namespace swima::server
