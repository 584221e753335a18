#include "swima/planner/guidance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace swima::planner {

using geom::Pose2;
using geom::Vec2;

GuidanceParams MakeDefaultGuidanceParams(double turning_radius_m) {
  GuidanceParams p;
  p.lookahead_m = 2.0 * turning_radius_m;
  p.acceptance_radius_m = turning_radius_m;
  p.search_window_m = 3.0 * turning_radius_m;
  return p;
}

namespace {

// Point at arc length s (clamped to the path), searching forward from segment `from`.
Vec2 PointAt(std::span<const PathPoint> path, std::size_t from, double s) {
  std::size_t i = from;
  while (i + 1 < path.size() && path[i + 1].s_m < s) ++i;
  if (i + 1 >= path.size()) return path.back().position();
  const double len = path[i + 1].s_m - path[i].s_m;
  const double t = len > 0.0 ? std::clamp((s - path[i].s_m) / len, 0.0, 1.0) : 0.0;
  return path[i].position() + t * (path[i + 1].position() - path[i].position());
}

}  // namespace

GuidanceOutput Guide(std::span<const PathPoint> path, const Pose2& pose,
                     const GuidanceParams& params, const GuidanceState& state) {
  if (path.empty()) throw std::invalid_argument("Guide: empty path");
  if (!(params.lookahead_m > 0.0)) throw std::invalid_argument("Guide: lookahead_m must be > 0");
  GuidanceOutput out;
  out.next = state;
  const Vec2 p = pose.position();
  const PathPoint& end = path.back();

  // project onto the path inside [progress, progress + window]
  std::size_t best_i = std::min(state.progress_index, path.size() - 1);
  double best_s = std::max(state.progress_s_m, path[best_i].s_m);
  double best_d2 = std::numeric_limits<double>::infinity();
  double best_cross = 0.0;
  const double window_end = state.progress_s_m + params.search_window_m;
  for (std::size_t i = best_i; i + 1 < path.size() && path[i].s_m <= window_end; ++i) {
    const Vec2 a = path[i].position();
    const Vec2 ab = path[i + 1].position() - a;
    const double len2 = geom::SquaredLength(ab);
    double t = len2 > 0.0 ? std::clamp(geom::Dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    double s = path[i].s_m + t * (path[i + 1].s_m - path[i].s_m);
    if (s < state.progress_s_m) {  // never behind the progress already made
      s = state.progress_s_m;
      t = path[i + 1].s_m > path[i].s_m ? (s - path[i].s_m) / (path[i + 1].s_m - path[i].s_m) : 0.0;
    }
    const Vec2 q = a + t * ab;
    const double d2 = geom::SquaredLength(p - q);
    if (d2 < best_d2 - 1e-15) {
      best_d2 = d2;
      best_i = i;
      best_s = s;
      best_cross = len2 > 0.0 ? geom::Cross(ab, p - q) / std::sqrt(len2) : 0.0;
    }
  }
  if (path.size() == 1) {
    best_d2 = geom::SquaredLength(p - end.position());
    best_s = 0.0;
  }
  out.next.progress_index = best_i;
  out.next.progress_s_m = best_s;
  out.cross_track_m = best_cross;
  out.on_lane = path[best_i].on_lane && (best_i + 1 >= path.size() || path[best_i + 1].on_lane);

  // accept the end point once near it and near the end of the path
  const double to_end = geom::Distance(p, end.position());
  const bool passed_end =
      to_end <= params.passed_end_radius_m && best_s >= end.s_m && path.size() >= 2 &&
      geom::Dot(p - end.position(), end.position() - path[path.size() - 2].position()) >= 0.0;
  if (state.finished || passed_end ||
      (to_end <= params.acceptance_radius_m && end.s_m - best_s <= params.acceptance_radius_m)) {
    out.next.finished = true;
    out.finished = true;
    out.target = end.position();
    out.heading_ref_rad = end.heading_rad;
    return out;
  }

  out.target = PointAt(path, best_i, best_s + params.lookahead_m);
  const Vec2 aim = out.target - p;
  out.heading_ref_rad =
      geom::SquaredLength(aim) > 1e-18 ? std::atan2(aim.y, aim.x) : path[best_i].heading_rad;
  return out;
}

}  // namespace swima::planner
