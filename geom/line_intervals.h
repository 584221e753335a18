// Where a line meets a shape: the parameter intervals t of origin + t * dir (dir a unit
// vector) inside a polygon or within a distance of a segment. Functions never throw.
#pragma once

#include <optional>
#include <vector>

#include "geom/interval.h"
#include "geom/polygon.h"

namespace swima::geom {

// Intervals inside the polygon (even-odd, so non-convex polygons give several), sorted.
std::vector<Interval> LinePolygonIntervals(const Polygon& polygon, Vec2 origin, Vec2 dir);
// The interval within `radius` of the segment a-b (the capsule around it), or nothing.
std::optional<Interval> LineCapsuleInterval(Vec2 origin, Vec2 dir, Vec2 a, Vec2 b, double radius);

}  // namespace swima::geom
