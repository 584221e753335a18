// The survey planner: allocation -> lanes -> per-agent paths (lanes joined by Dubins transits).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>

#include "swima/planner/pond_snapshot.h"
#include "swima/planner/survey_types.h"
#include "swima/planner/transit_planner.h"

namespace swima::planner {

struct PlannerConfig {
  std::uint64_t seed = 1;  // the mission seed: same seed, same paths
  TransitParams transit;
  double turn_margin_m = 0.01;         // free water kept beyond R ahead of every lane end
  double min_lane_length_m = 0.02;     // shorter lane pieces are dropped
  double lane_extra_margin_m = 0.003;  // lanes keep clearance + this (>= check_step / 2)
  double trim_step_m = 0.02;           // extra lane-end trim per retry when a turn does not fit
  double max_trim_factor = 2.0;        // ... up to this many turning radii
  unsigned max_failed_transits = 3;    // consecutive unreachable lanes before an agent gives up
  unsigned threads = 1;                // agents planned in parallel (results do not depend on it)
};
PlannerConfig MakeDefaultPlannerConfig();

// Plans surveys over one pond snapshot. Const and thread-safe once built.
class SurveyPlanner {
 public:
  // Seeds OMPL (once per process, see SeedOmplOnce) from config.seed.
  SurveyPlanner(std::shared_ptr<const PondSnapshot> pond, PlannerConfig config);

  // Splits the region among the agents (AllocateStrips), builds each band's lanes and plans each
  // agent's path: start -> lanes (skip order, see OrderLines) -> retrieval. Agents come back in
  // the order given. Throws std::invalid_argument for bad input (swath <= 0, repeated ids).
  SurveyPlan Plan(const SurveyDef& survey, std::span<const AgentSpec> agents) const;

  // After losing an agent: re-splits the lanes of `previous` not in done_lane_ids among `agents`
  // (their current poses and ranges) and plans them again. Bands of the result describe the lines
  // each agent got; their area is lane length x swath.
  SurveyPlan Replan(const SurveyDef& survey, const SurveyPlan& previous,
                    std::span<const std::uint32_t> done_lane_ids,
                    std::span<const AgentSpec> agents) const;

  // One agent's path over the given lanes (all on lines along `along`).
  AgentPlan PlanAgent(const AgentSpec& agent, std::span<const LaneSegment> lanes, const Vec2& along,
                      const std::optional<Pose2>& retrieval) const;

  const TransitPlanner& transit() const { return transit_; }
  const PlannerConfig& config() const { return config_; }
  const PondSnapshot& pond() const { return *pond_; }

 private:
  std::shared_ptr<const PondSnapshot> pond_;
  PlannerConfig config_;
  TransitPlanner transit_;
};

}  // namespace swima::planner
