// Plane geometry for the mapper: points and polygons in SI metres (world frame, y up).
#pragma once

#include <vector>

namespace swima::mapping {

struct Point {
  double x_m = 0.0;
  double y_m = 0.0;
};

// A simple polygon as its vertex list (no repeated closing vertex), either orientation.
using Polygon = std::vector<Point>;

// Even-odd point-in-polygon test; a polygon with fewer than 3 vertices contains nothing.
bool Contains(const Polygon& polygon, Point point);

double Distance(Point a, Point b);

}  // namespace swima::mapping
