// The survey planner: allocation -> lanes -> per-agent paths (lanes joined by Dubins transits).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>

#include "swima/planner/pond_snapshot.h"
#include "swima/planner/survey_types.h"
#include "swima/planner/transit_planner.h"

namespace swima::planner {

// How far one Plan or Replan has got, for a caller's progress line.
struct PlanProgress {
  std::size_t agents_done = 0;
  std::size_t agents_total = 0;
  std::size_t lanes_done = 0;  // lane segments swept or skipped so far, every agent together
  std::size_t lanes_total = 0;
  double elapsed_s = 0.0;  // wall clock since the call began
};

// Thrown by Plan and Replan when planning takes longer than PlannerConfig::time_limit_s.
class PlanTimeLimitExceeded : public std::runtime_error {
 public:
  PlanTimeLimitExceeded(double limit_s, const PlanProgress& progress);
  double limit_s() const { return limit_s_; }
  const PlanProgress& progress() const { return progress_; }

 private:
  double limit_s_;
  PlanProgress progress_;
};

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
  // Wall-clock limit on one Plan or Replan: past it they throw PlanTimeLimitExceeded. The only
  // clock the planner reads; it ends a plan and never changes a path. Infinity: no limit.
  double time_limit_s = std::numeric_limits<double>::infinity();
  // Called about every progress_period_s of a Plan or Replan (not at all when it is quicker),
  // from one planning thread at a time.
  std::function<void(const PlanProgress&)> on_progress;
  double progress_period_s = 1.0;
};
PlannerConfig MakeDefaultPlannerConfig();

class PlanBudget;  // internal (src/plan_budget.h): the time limit and the progress count

// Plans surveys over one pond snapshot. Const and thread-safe once built.
class SurveyPlanner {
 public:
  // Seeds OMPL (once per process, see SeedOmplOnce) from config.seed.
  SurveyPlanner(std::shared_ptr<const PondSnapshot> pond, PlannerConfig config);

  // Splits the region among the agents (AllocateStrips), builds each band's lanes and plans each
  // agent's path: start -> lanes (skip order, see OrderLines) -> retrieval. Agents come back in
  // the order given. Throws std::invalid_argument for bad input (swath <= 0, repeated ids),
  // PlanTimeLimitExceeded past config.time_limit_s.
  SurveyPlan Plan(const SurveyDef& survey, std::span<const AgentSpec> agents) const;

  // After losing an agent: re-splits the lanes of `previous` not in done_lane_ids among `agents`
  // (their current poses and ranges) and plans them again. Bands of the result describe the lines
  // each agent got; their area is lane length x swath.
  SurveyPlan Replan(const SurveyDef& survey, const SurveyPlan& previous,
                    std::span<const std::uint32_t> done_lane_ids,
                    std::span<const AgentSpec> agents) const;

  // One agent's path over the given lanes (all on lines along `along`); within the time limit.
  AgentPlan PlanAgent(const AgentSpec& agent, std::span<const LaneSegment> lanes,
                      const geom::Vec2& along, const std::optional<geom::Pose2>& retrieval) const;

  const TransitPlanner& transit() const { return transit_; }
  const PlannerConfig& config() const { return config_; }
  const PondSnapshot& pond() const { return *pond_; }

 private:
  // PlanAgent counting its lanes in `budget` (which throws past the time limit).
  AgentPlan PlanAgentWithin(const AgentSpec& agent, std::span<const LaneSegment> lanes,
                            const geom::Vec2& along, const std::optional<geom::Pose2>& retrieval,
                            PlanBudget& budget) const;

  std::shared_ptr<const PondSnapshot> pond_;
  PlannerConfig config_;
  TransitPlanner transit_;
};

}  // namespace swima::planner
