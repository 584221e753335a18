// What the survey's plan is made from, all derived from the mission: the planner's pond, its
// configuration, the survey and one spec per agent, with the closed-loop figures the planner
// assumes. survey.cpp plans with these, and bench/planner/scale_plan_bench.cpp times exactly
// the same plan.
#pragma once

#include <cstddef>
#include <vector>

#include "mission/mission.h"
#include "swima/planner/survey_planner.h"

namespace swima::server {

// Turning radius the planner assumes: the simulated Swima's closed-loop figures (heading hold
// at 2 Hz: ~31 mm/s; turns 11-15 deg/s -> R = v / omega ~0.12 m). Its speed and endurance are
// measured per agent (energy_estimator.h), from the mission's prior.
inline constexpr double kTurningRadiusM = 0.12;
// A swimming agent near its energy recall has its way home planned again this often: 5 s
// (about 0.15 m of swimming) keeps the length current at a few transit plans per agent.
inline constexpr double kHomeCheckS = 5.0;
// Half the hull length plus the tracker's noise and a heading-only robot's overshoot.
inline constexpr double kPlanClearanceM = 0.06;

planner::PondDef SurveyPondDef(const mission::Mission& m);
planner::PlannerConfig SurveyPlannerConfig(const mission::Mission& m, unsigned threads);
planner::SurveyDef SurveyDefOf(const mission::Mission& m);
// Where n agents park at a retrieval point: the points of a triangular lattice kSlotSpacingM
// apart nearest to it, in free water (the planner's clearance from every wall), nearest first,
// each facing away from the survey region's centroid (the way an agent arrives). Fewer than n
// when the water within kMaxSlotRadiusM of the point has no room for them all.
inline constexpr double kSlotSpacingM = 0.07;  // hull length 0.04 m (paper) + 2 x 15 mm
inline constexpr double kMaxSlotRadiusM = 1.0;
// The home leg ends within kHomeAcceptanceM of the slot, or as the agent passes it within a
// turning radius: tight enough that a slot 0.14 m out (the 19th) still parks the agent within
// the 0.25 m retrieval area, without circling a point it cannot turn onto.
inline constexpr double kHomeAcceptanceM = 0.05;
// A recalled agent with no transit home swims away from the nearest wall and plans again this
// often: 28 mm in a second at the prior's speed, a quarter of the planner's clearance margin per
// try.
inline constexpr double kRecallRetryS = 1.0;
// The survey ends once every agent has been parked this long: its tails-off command has
// reached the firmware (one 10 Hz command period and the link's latency, with margin).
inline constexpr double kParkSettleS = 0.5;
std::vector<geom::Pose2> RetrievalSlots(const planner::PondSnapshot& pond, geom::Vec2 point,
                                        geom::Vec2 region_centroid, size_t n);

// One spec per start pose: range from the energy prior (a full cell) less the mission's reserve;
// each agent returns to its own slot at the survey's retrieval point, or to its start without one
// (or when the slots run out).
std::vector<planner::AgentSpec> SurveyAgentSpecs(const mission::Mission& m,
                                                 const std::vector<mission::StartPose>& starts,
                                                 const planner::PondSnapshot& pond);

}  // namespace swima::server
