// The survey as the server runs it: a plan from the planner, guidance of each agent along its
// path, re-planning when an agent is lost, energy-aware recall, and coverage bookkeeping.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "energy_estimator.h"
#include "geom/grid_spec.h"
#include "mission/mission.h"
#include "swima/planner/guidance.h"
#include "swima/planner/survey_planner.h"

namespace swima::server {

struct SurveyAgentInput {
  bool have_pose = false;
  double x_m = 0, y_m = 0, psi_rad = 0;
  double soc = 1.0;
  AgentHealth health = AgentHealth::kRunning;  // as its telemetry last said
  uint32_t brownouts = 0;                      // its telemetry's count since start
  bool lost = false;                           // browned out, off, or silent
};

// Survey::Phase() and the run's end, as rt/swarm/mission_status names them (idl/TOPICS.md).
inline constexpr const char* kPhaseSurveying = "surveying";  // some agent is on its lanes
inline constexpr const char* kPhaseAdaptive = "adaptive";    // lanes done: unsampled water
inline constexpr const char* kPhaseHoming = "homing";        // the rest are going home
inline constexpr const char* kPhaseParked = "parked";  // every agent home or lost: the end nears
inline constexpr const char* kPhaseDone = "done";      // the run is over (the last sample)

struct SurveyCommand {
  bool active = false;     // false: tails off (done, recalled and home, or lost)
  double heading_rad = 0;  // pond frame
};

class Survey {
 public:
  // Plans from the mission's start poses, within survey.plan_time_limit_s (each re-plan too:
  // planner::PlanTimeLimitExceeded past it), calling on_progress about once a second of
  // planning, on `threads` threads (the plan does not depend on it). Throws std::runtime_error
  // when nothing can be planned.
  Survey(const mission::Mission& m, const std::vector<mission::StartPose>& starts,
         std::function<void(const planner::PlanProgress&)> on_progress = {}, unsigned threads = 2);

  // One control step: guidance for every agent, re-planning and recall as needed.
  std::vector<SurveyCommand> Step(double t_s, const std::vector<SurveyAgentInput>& agents);

  double CoverageFraction() const;
  nlohmann::json Report() const;  // lanes, turns, path lengths, replans (no wall time)
  double planning_wall_ms() const { return planning_wall_ms_; }
  const planner::SurveyPlan& plan() const { return plan_; }
  bool Complete() const;
  // Every agent has been home (parked, tails off) or lost for kParkSettleS: the survey's end.
  bool Ended(double t_s) const;
  // Every agent is home (parked, tails off) or lost.
  bool AllDone() const;
  // What the agents still out are doing: kPhaseSurveying, kPhaseAdaptive, kPhaseHoming or
  // kPhaseParked (survey_phase.cpp).
  const char* Phase() const;

  // The server's checkpoint (server_checkpoint.cpp): every field a step changes, both ways.
  template <class Ar>
  void Io(Ar& ar);

 private:
  void MarkCoverage(double x_m, double y_m);
  void Replan(const std::vector<SurveyAgentInput>& agents);
  // Adaptive phase: a transit to the nearest unsampled reachable cell; false when none is left.
  bool PlanAdaptiveLeg(size_t i, const SurveyAgentInput& a);
  // Agent i's predicted range, less the mission's reserve, is down to its way home plus the
  // margin (energy_recall.cpp); plans that way home now and then to know its length.
  bool EnergyLow(size_t i, const SurveyAgentInput& a, double t_s);
  // The longest way home from where agent i is that the survey expects (energy_recall.cpp).
  double HomeBoundM(size_t i, const SurveyAgentInput& a) const;
  // Its energy estimate and prediction, for the report.
  EnergyPrediction Prediction(size_t i) const { return EnergyPredict(energy_prior_, energy_[i]); }
  // Sends agent i home (to home_poses_[i]) along a planned transit.
  void Recall(size_t i, const SurveyAgentInput& a);
  // Heading away from the nearest wall or obstacle edge at the agent's position.
  double AwayFromWalls(const SurveyAgentInput& a) const;

  const mission::Mission& m_;
  std::shared_ptr<const planner::PondSnapshot> pond_;
  std::unique_ptr<planner::SurveyPlanner> planner_;
  planner::SurveyDef survey_;
  planner::SurveyPlan plan_;
  planner::GuidanceParams guidance_params_;
  std::vector<planner::GuidanceState> guidance_;
  std::vector<int> plan_index_;          // agent -> index in plan_.agents, -1 if none
  std::vector<geom::Pose2> home_poses_;  // each agent's retrieval slot (or its start)
  planner::GuidanceParams home_guidance_params_;
  std::vector<uint8_t> lost_, recalled_, finished_;
  std::vector<uint8_t> home_;           // parked at its home pose, tails off
  std::vector<double> recall_retry_s_;  // recalled without a path: plan again at this time
  std::vector<std::vector<planner::PathPoint>> recall_paths_;    // home, around obstacles
  std::vector<std::vector<planner::PathPoint>> adaptive_paths_;  // to unsampled water
  std::vector<uint8_t> adaptive_done_;                           // nothing left for it
  std::vector<uint8_t> unreachable_;                             // cells no transit reaches
  uint32_t adaptive_legs_ = 0;
  double all_home_since_s_ = -1.0;
  // all_home_since_s_ < 0: some agent is still out
  uint32_t energy_recalls_ = 0;  // recalled by its energy (not at the survey's end)
  std::vector<uint32_t> done_lanes_;
  std::vector<uint32_t> current_lane_;
  EnergyPrior energy_prior_;
  std::vector<EnergyEstimate> energy_;  // per agent, from its poses and telemetry
  std::vector<uint8_t> swimming_;       // commanded to swim at the last step
  std::vector<double> home_length_m_;   // its way home, as last planned (< 0: not yet)
  std::vector<double> home_check_s_;    // plan that way home again at this time
  uint32_t replans_ = 0;
  double planning_wall_ms_ = 0;
  geom::GridSpec grid_;  // coverage grid over the region's bounding box
  std::vector<uint8_t> in_region_, covered_;
  size_t region_cells_ = 0, covered_cells_ = 0;
};

}  // namespace swima::server
