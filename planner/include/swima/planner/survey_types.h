// What the caller asks the planner for (survey, agents) and what it gets back (lanes, paths).
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "geom/ccw_polygon.h"
#include "geom/polygon.h"
#include "geom/pose2.h"
#include "geom/vec2.h"

namespace swima::planner {

constexpr std::uint32_t kNoLane = std::numeric_limits<std::uint32_t>::max();

// One agent as the planner sees it.
struct AgentSpec {
  std::uint32_t id = 0;
  geom::Pose2 start;                     // tracker pose now
  double range_m = 0.0;                  // endurance x speed, less the caller's reserve
  double turning_radius_m = 0.1;         // R = v / omega; 0.0224 m/s at 11-14 deg/s is 0.09-0.12 m
  std::optional<geom::Pose2> retrieval;  // overrides SurveyDef::retrieval for this agent
};

// The survey: the region to sweep and the sensor's swath.
struct SurveyDef {
  geom::CcwPolygon region;                // inside the pond
  double swath_m = 0.12;                  // lane spacing never exceeds this
  std::optional<double> sweep_angle_rad;  // lane direction; default: the min-width direction
  std::optional<geom::Pose2> retrieval;   // where agents go after their last lane
};

// The default survey of MakeDefaultPondDef(): the pond less a 0.1 m border, swath 0.12 m.
SurveyDef MakeDefaultSurveyDef();

// A straight piece of a lane, from a to b (b - a points along the sweep direction).
struct LaneSegment {
  std::uint32_t id = 0;
  std::uint32_t line = 0;  // lanes on the same line share it; lines are numbered across the sweep
  std::uint32_t agent_id = 0;
  double offset_m = 0.0;  // position of the line across the sweep direction
  geom::Vec2 a;
  geom::Vec2 b;
  double length_m() const { return geom::Distance(a, b); }
};

// One point of a dense path.
struct PathPoint {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;
  double s_m = 0.0;                 // arc length from the path's start
  std::uint32_t lane_id = kNoLane;  // the lane being sampled, kNoLane on transit
  bool on_lane = false;             // sampling (true) or transit (false)
  geom::Vec2 position() const { return {x_m, y_m}; }
};

enum class PlanStatus : std::uint8_t {
  kOk,            // every lane and the retrieval point reached
  kPartial,       // some lanes skipped or retrieval unreachable; the rest is planned
  kNoSolution,    // nothing reachable from the start pose
  kInvalidStart,  // the start pose is not in free water
};
const char* PlanStatusName(PlanStatus status);

struct AgentPlan {
  std::uint32_t agent_id = 0;
  PlanStatus status = PlanStatus::kNoSolution;
  std::vector<PathPoint> path;
  std::vector<std::uint32_t> lane_ids;          // in visiting order
  std::vector<std::uint32_t> skipped_lane_ids;  // unreachable lanes
  std::uint32_t lane_count = 0;                 // lane segments swept
  std::uint32_t turn_count = 0;                 // lane-to-lane turns (change of line)
  std::uint32_t detour_count = 0;               // transits between segments of one line
  double path_length_m = 0.0;
  double lane_length_m = 0.0;
  double transit_length_m = 0.0;
  double range_m = 0.0;
  bool within_range = false;
  bool reaches_retrieval = false;
  std::uint32_t direct_transits = 0;   // plain Dubins curves (fast path)
  std::uint32_t sampled_transits = 0;  // transits found by the OMPL planner
};

// A band of the survey region across the sweep direction, owned by one agent.
struct Band {
  std::uint32_t agent_id = 0;
  double lo_m = 0.0;  // across-sweep coordinates
  double hi_m = 0.0;
  double area_m2 = 0.0;  // surveyable area (region less obstacles)
};

struct Allocation {
  double sweep_angle_rad = 0.0;
  geom::Vec2 along{1.0, 0.0};   // lane direction
  geom::Vec2 across{0.0, 1.0};  // along rotated +90 deg
  double total_area_m2 = 0.0;
  std::vector<Band> bands;
};

struct SurveyPlan {
  Allocation allocation;
  std::vector<LaneSegment> lanes;  // every lane of the survey, with its owner
  std::vector<AgentPlan> agents;
  PlanStatus status = PlanStatus::kOk;  // the worst agent status
};

}  // namespace swima::planner
