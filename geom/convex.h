// Convex polygons: the convexity test, the convex hull and the hull's narrowest direction
// (rotating calipers). Functions never throw.
#pragma once

#include <vector>

#include "geom/polygon.h"

namespace swima::geom {

// True when every turn of the polygon goes the same way (collinear vertices allowed); false
// for fewer than 3 vertices.
bool IsConvex(const Polygon& polygon);
// Andrew's monotone chain: the hull counter-clockwise from the lowest-x (then lowest-y) point,
// collinear points dropped. Fewer than 3 points come back sorted.
Polygon ConvexHull(std::vector<Vec2> points);
// Direction (radians, in [0, pi)) parallel to the convex-hull edge across which the polygon
// is narrowest: lanes along it sweep the polygon with the fewest lanes. 0 for a degenerate
// polygon.
double MinWidthSweepAngle(const Polygon& polygon);

}  // namespace swima::geom
