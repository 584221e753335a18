// Polygon clipping by half-planes (Sutherland-Hodgman). Functions never throw; an empty
// result is an empty vertex list.
#pragma once

#include "geom/polygon.h"

namespace swima::geom {

// The part of `polygon` where Dot(normal, p) <= offset. The area is exact even for a
// non-convex polygon, whose result may gain zero-area bridges.
Polygon ClipHalfPlane(const Polygon& polygon, Vec2 normal, double offset);
// `subject` clipped by a convex counter-clockwise polygon (the half-planes of its edges).
Polygon ClipConvex(const Polygon& subject, const Polygon& convex_ccw);

}  // namespace swima::geom
