#include "geom/convex.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace swima::geom {

bool IsConvex(const Polygon& polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) return false;
  int sign = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e1 = polygon[(i + 1) % n] - polygon[i];
    const Vec2 e2 = polygon[(i + 2) % n] - polygon[(i + 1) % n];
    const double c = Cross(e1, e2);
    if (std::abs(c) < 1e-12) continue;
    const int s = c > 0.0 ? 1 : -1;
    if (sign == 0) sign = s;
    if (s != sign) return false;
  }
  return true;
}

Polygon ConvexHull(std::vector<Vec2> points) {
  std::sort(points.begin(), points.end(),
            [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  if (points.size() < 3) return points;
  Polygon hull(2 * points.size());
  std::size_t k = 0;
  for (const Vec2& p : points) {  // lower hull
    while (k >= 2 && Cross(hull[k - 1] - hull[k - 2], p - hull[k - 2]) <= 0.0) --k;
    hull[k++] = p;
  }
  const std::size_t lower = k + 1;
  for (std::size_t i = points.size() - 1; i-- > 0;) {  // upper hull
    const Vec2& p = points[i];
    while (k >= lower && Cross(hull[k - 1] - hull[k - 2], p - hull[k - 2]) <= 0.0) --k;
    hull[k++] = p;
  }
  hull.resize(k - 1);
  return hull;
}

double MinWidthSweepAngle(const Polygon& polygon) {
  const Polygon hull = ConvexHull(polygon);
  if (hull.size() < 3) return 0.0;
  double best_width = std::numeric_limits<double>::infinity();
  double best_angle = 0.0;
  const std::size_t n = hull.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e = hull[(i + 1) % n] - hull[i];
    const double len = Length(e);
    if (len < 1e-12) continue;
    const Vec2 u = e / len;
    double width = 0.0;
    for (const Vec2& v : hull) width = std::max(width, std::abs(Cross(u, v - hull[i])));
    if (width < best_width - 1e-12) {
      best_width = width;
      best_angle = std::atan2(u.y, u.x);
    }
  }
  // the edge's direction folded onto [0, pi): lanes run both ways
  double angle = std::fmod(best_angle, std::numbers::pi);
  if (angle < 0.0) angle += std::numbers::pi;
  if (angle > std::numbers::pi - 1e-12) angle = 0.0;
  return angle;
}

}  // namespace swima::geom
