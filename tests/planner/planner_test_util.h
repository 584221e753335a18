// Helpers shared by the planner tests: an independent clearance check, scenes, a unicycle.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "geom/angle.h"
#include "swima/planner/pond_snapshot.h"
#include "swima/planner/survey_types.h"

namespace swima::planner::test {
using geom::Polygon;
using geom::Pose2;
using geom::Vec2;

// Clearance of a point computed from the raw polygons (not the snapshot's grid).
inline double IndependentClearance(const PondDef& def, const Vec2& p) {
  auto inside = [](const Polygon& poly, const Vec2& q) {
    bool in = false;
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
      if ((poly[i].y > q.y) != (poly[j].y > q.y) &&
          q.x < poly[i].x + (q.y - poly[i].y) * (poly[j].x - poly[i].x) / (poly[j].y - poly[i].y)) {
        in = !in;
      }
    }
    return in;
  };
  auto dist = [](const Polygon& poly, const Vec2& q) {
    double d = 1e9;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Vec2 a = poly[i];
      const Vec2 b = poly[(i + 1) % poly.size()];
      const Vec2 ab = b - a;
      const double t = std::clamp(geom::Dot(q - a, ab) / geom::SquaredLength(ab), 0.0, 1.0);
      d = std::min(d, geom::Length(a + t * ab - q));
    }
    return d;
  };
  double d = dist(def.boundary, p);
  bool ok = inside(def.boundary, p);
  for (const Polygon& o : def.obstacles) {
    d = std::min(d, dist(o, p));
    ok = ok && !inside(o, p);
  }
  return ok ? d : -d;
}

// Walks a polyline every `step` metres and returns the smallest independent clearance.
inline double MinClearanceAlong(const PondDef& def, const std::vector<Vec2>& points, double step) {
  double worst = 1e9;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Vec2 a = points[i];
    const Vec2 b = points[i + 1];
    const auto n = static_cast<int>(std::max(1.0, std::ceil(geom::Length(b - a) / step)));
    for (int k = 0; k < n; ++k)
      worst =
          std::min(worst, IndependentClearance(def, a + (b - a) * (k / static_cast<double>(n))));
  }
  if (!points.empty()) worst = std::min(worst, IndependentClearance(def, points.back()));
  return worst;
}

// Eight agents along the west wall of the default pond, heading east.
inline std::vector<AgentSpec> DefaultAgents(int count = 8, double radius = 0.1) {
  std::vector<AgentSpec> agents;
  const double ranges[8] = {60.0, 90.0, 75.0, 120.0, 60.0, 105.0, 70.0, 85.0};
  for (int i = 0; i < count; ++i) {
    AgentSpec a;
    a.id = static_cast<std::uint32_t>(100 + i);
    a.start = {0.25, 0.45 + 2.1 * i / std::max(1, count - 1), 0.0};
    a.range_m = ranges[i % 8];
    a.turning_radius_m = radius;
    agents.push_back(a);
  }
  return agents;
}

// The paper's robot reduced to a unicycle: constant speed, turn rate from a saturating heading
// controller (saturates at 15 deg of heading error, like the firmware's PI gain).
struct Unicycle {
  Pose2 pose;
  double speed_m_s = 0.0224;
  double max_turn_rate_rad_s = 12.0 * std::numbers::pi / 180.0;

  void Step(double heading_ref_rad, double dt_s) {
    const double err = geom::WrapAngle(heading_ref_rad - pose.heading_rad);
    const double rate = max_turn_rate_rad_s * std::clamp(err / 0.2618, -1.0, 1.0);
    pose.heading_rad = geom::WrapAngle(pose.heading_rad + rate * dt_s);
    pose.x_m += speed_m_s * std::cos(pose.heading_rad) * dt_s;
    pose.y_m += speed_m_s * std::sin(pose.heading_rad) * dt_s;
  }
};

}  // namespace swima::planner::test
