#include "swima/mapping/geometry.h"

#include <cmath>

namespace swima::mapping {

bool Contains(const Polygon& polygon, Point point) {
  const std::size_t n = polygon.size();
  if (n < 3) return false;
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Point& a = polygon[i];
    const Point& b = polygon[j];
    // the edge a-b straddles the horizontal line through the point, and crosses it to the right
    if ((a.y_m > point.y_m) != (b.y_m > point.y_m)) {
      const double x_cross = a.x_m + (point.y_m - a.y_m) * (b.x_m - a.x_m) / (b.y_m - a.y_m);
      if (point.x_m < x_cross) inside = !inside;
    }
  }
  return inside;
}

double Distance(Point a, Point b) {
  return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m);
}

}  // namespace swima::mapping
