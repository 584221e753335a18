// What the survey's plan is made from, all derived from the mission: the planner's pond, its
// configuration, the survey and one spec per agent, with the closed-loop figures the planner
// assumes. survey.cpp plans with these, and bench/planner/scale_plan_bench.cpp times exactly
// the same plan.
#pragma once

#include <vector>

#include "mission/mission.h"
#include "swima/planner/survey_planner.h"

namespace swima::server {

// Speed and turning radius the planner assumes: the simulated Swima's closed-loop figures
// (heading hold at 2 Hz: ~31 mm/s; turns 11-15 deg/s -> R = v / omega ~0.12 m).
inline constexpr double kSpeedMS = 0.028;
inline constexpr double kTurningRadiusM = 0.12;
// The paper's power path resets the MCU with about half the charge left (Sec. III-C): the
// server treats SOC 0.5 as empty and plans the range over the half above it.
inline constexpr double kEmptySoc = 0.5;
inline constexpr double kClosedLoopEnduranceS = 515.0;  // first brown-out in closed loop, 14 mAh
// Half the hull length plus the tracker's noise and a heading-only robot's overshoot.
inline constexpr double kPlanClearanceM = 0.06;

planner::PondDef SurveyPondDef(const mission::Mission& m);
planner::PlannerConfig SurveyPlannerConfig(const mission::Mission& m, unsigned threads);
planner::SurveyDef SurveyDefOf(const mission::Mission& m);
// One spec per start pose: range from the battery less the mission's reserve; each agent
// returns to its start when the survey has no retrieval point.
std::vector<planner::AgentSpec> SurveyAgentSpecs(const mission::Mission& m,
                                                 const std::vector<mission::StartPose>& starts,
                                                 const planner::SurveyDef& survey);

}  // namespace swima::server
