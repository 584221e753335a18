// Line-of-sight guidance for a heading-only robot: path + tracker pose -> heading reference.
#pragma once

#include <cstddef>
#include <span>

#include "geom/pose2.h"
#include "geom/vec2.h"
#include "swima/planner/survey_types.h"

namespace swima::planner {

struct GuidanceParams {
  double lookahead_m = 0.24;          // >= 2R keeps the commanded curvature reachable
  double acceptance_radius_m = 0.12;  // >= R so the robot does not circle the end point
  double search_window_m = 0.36;      // how far ahead of the current progress to look for the
                                      // nearest path point (progress never goes back)
  // Also accept the end once the robot has passed it (its projection is at the end and it is
  // ahead of the end along the last segment) within this distance, rather than circle back to
  // a point it cannot turn onto; 0: off. Lets a tight acceptance radius end without circling.
  double passed_end_radius_m = 0.0;
};
GuidanceParams MakeDefaultGuidanceParams(double turning_radius_m = 0.12);

// What guidance remembers between calls.
struct GuidanceState {
  std::size_t progress_index = 0;  // path segment [i, i + 1] the robot was last projected on
  double progress_s_m = 0.0;       // arc length of that projection
  bool finished = false;
};

struct GuidanceOutput {
  double heading_ref_rad = 0.0;
  double cross_track_m = 0.0;  // signed, positive when the robot is left of the path
  geom::Vec2 target;           // the lookahead point
  bool on_lane = false;        // the projected segment is sampling, not transit
  bool finished = false;       // the end point has been accepted
  GuidanceState next;          // pass back in on the next call
};

// Lookahead-based LOS guidance (Fossen): project the pose onto the path within the window ahead of
// the current progress, take the point lookahead_m further along the path, steer at it. On a
// straight path this is Fossen's psi_d = gamma_p + atan(-e / Delta). Progress is monotone, so the
// robot never jumps back to an earlier lane where paths cross. Pure: depends only on its inputs.
// Throws std::invalid_argument for an empty path or non-positive lookahead.
GuidanceOutput Guide(std::span<const PathPoint> path, const geom::Pose2& pose,
                     const GuidanceParams& params, const GuidanceState& state);

}  // namespace swima::planner
