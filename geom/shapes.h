// Shape generators for ponds, rocks and tests. Output is counter-clockwise.
#pragma once

#include "geom/polygon.h"

namespace swima::geom {

Polygon MakeRectangle(Vec2 center, double width, double height, double rotation_rad = 0.0);
// Corners replaced by quarter circles of `corner_radius` (clamped to half the shorter side),
// each approximated by `corner_segments` chords.
Polygon MakeRoundedRectangle(Vec2 center, double width, double height, double corner_radius,
                             int corner_segments = 8, double rotation_rad = 0.0);
Polygon MakeEllipse(Vec2 center, double radius_x, double radius_y, int segments = 32,
                    double rotation_rad = 0.0);

}  // namespace swima::geom
