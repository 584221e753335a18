// Plane geometry for the planner: poses, polygons, intervals on lines. SI metres and radians.
#pragma once

#include <Eigen/Core>
#include <numbers>
#include <optional>
#include <vector>

namespace swima::planner {

using Vec2 = Eigen::Vector2d;

// A pose on the water: position and heading (0 = +x, counter-clockwise positive).
struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;

  Vec2 position() const { return {x_m, y_m}; }
};

// A simple polygon as its vertex list (no repeated closing vertex).
using Polygon = std::vector<Vec2>;

// A closed interval [lo, hi] of a line parameter.
struct Interval {
  double lo = 0.0;
  double hi = 0.0;
  double length() const { return hi - lo; }
};

// Wraps an angle to (-pi, pi].
double WrapAngle(double angle_rad);
double Cross(const Vec2& a, const Vec2& b);
Vec2 UnitFromAngle(double angle_rad);

// Signed area (> 0 for counter-clockwise vertex order) and absolute area.
double SignedArea(const Polygon& polygon);
double Area(const Polygon& polygon);
// Even-odd point-in-polygon test.
bool Contains(const Polygon& polygon, const Vec2& point);
bool IsConvex(const Polygon& polygon);
// Returns the polygon in counter-clockwise order.
Polygon MakeCounterClockwise(Polygon polygon);
Polygon ConvexHull(std::vector<Vec2> points);

// Distance from `point` to the segment a-b.
double SegmentDistance(const Vec2& point, const Vec2& a, const Vec2& b);

// Keeps the part of `polygon` where normal . p <= offset (Sutherland-Hodgman; exact area even
// for non-convex input, which may gain zero-area bridges).
Polygon ClipHalfPlane(const Polygon& polygon, const Vec2& normal, double offset);
// Clips `subject` by a convex counter-clockwise polygon.
Polygon ClipConvex(const Polygon& subject, const Polygon& convex_ccw);

// Direction (radians, in [0, pi)) of lanes that sweep the polygon with the fewest lanes: parallel
// to the convex-hull edge whose perpendicular width is smallest (rotating calipers).
double MinWidthSweepAngle(const Polygon& polygon);

// Parameter intervals t where origin + t * dir (dir a unit vector) lies inside the polygon.
std::vector<Interval> LinePolygonIntervals(const Polygon& polygon, const Vec2& origin,
                                           const Vec2& dir);
// Parameter interval where origin + t * dir lies within `radius` of the segment a-b.
std::optional<Interval> LineCapsuleInterval(const Vec2& origin, const Vec2& dir, const Vec2& a,
                                            const Vec2& b, double radius);
// Sorted, merged union of intervals.
std::vector<Interval> UnionIntervals(std::vector<Interval> intervals);
// Parts of `keep` not covered by `remove` (both need not be sorted).
std::vector<Interval> SubtractIntervals(const std::vector<Interval>& keep,
                                        const std::vector<Interval>& remove);
std::vector<Interval> IntersectIntervals(const std::vector<Interval>& a,
                                         const std::vector<Interval>& b);

// Shape helpers (counter-clockwise).
Polygon MakeRectangle(const Vec2& center, double width_m, double height_m);
Polygon MakeRoundedRectangle(const Vec2& center, double width_m, double height_m,
                             double corner_radius_m, int segments_per_corner = 8);

}  // namespace swima::planner
