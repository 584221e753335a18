#include "swima/planner/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace swima::planner {

double WrapAngle(double angle_rad) {
  double a = std::fmod(angle_rad + std::numbers::pi, 2.0 * std::numbers::pi);
  if (a <= 0.0) a += 2.0 * std::numbers::pi;
  return a - std::numbers::pi;
}

double Cross(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

Vec2 UnitFromAngle(double angle_rad) {
  return {std::cos(angle_rad), std::sin(angle_rad)};
}

double SignedArea(const Polygon& polygon) {
  double twice = 0.0;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) twice += Cross(polygon[i], polygon[(i + 1) % n]);
  return 0.5 * twice;
}

double Area(const Polygon& polygon) {
  return std::abs(SignedArea(polygon));
}

bool Contains(const Polygon& polygon, const Vec2& point) {
  bool inside = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[j];
    if ((a.y() > point.y()) != (b.y() > point.y())) {
      const double x = a.x() + (point.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (point.x() < x) inside = !inside;
    }
  }
  return inside;
}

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

Polygon MakeCounterClockwise(Polygon polygon) {
  if (SignedArea(polygon) < 0.0) std::reverse(polygon.begin(), polygon.end());
  return polygon;
}

Polygon ConvexHull(std::vector<Vec2> points) {
  std::sort(points.begin(), points.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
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

double SegmentDistance(const Vec2& point, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = len2 > 0.0 ? (point - a).dot(ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (a + t * ab - point).norm();
}

Polygon ClipHalfPlane(const Polygon& polygon, const Vec2& normal, double offset) {
  Polygon out;
  const std::size_t n = polygon.size();
  out.reserve(n + 4);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % n];
    const double da = normal.dot(a) - offset;
    const double db = normal.dot(b) - offset;
    if (da <= 0.0) out.push_back(a);
    if ((da <= 0.0) != (db <= 0.0)) out.push_back(a + (b - a) * (da / (da - db)));
  }
  return out;
}

Polygon ClipConvex(const Polygon& subject, const Polygon& convex_ccw) {
  Polygon out = subject;
  const std::size_t n = convex_ccw.size();
  for (std::size_t i = 0; i < n && !out.empty(); ++i) {
    const Vec2& a = convex_ccw[i];
    const Vec2 e = convex_ccw[(i + 1) % n] - a;
    const Vec2 outward(e.y(), -e.x());
    out = ClipHalfPlane(out, outward, outward.dot(a));
  }
  return out;
}

double MinWidthSweepAngle(const Polygon& polygon) {
  const Polygon hull = ConvexHull(polygon);
  if (hull.size() < 3) return 0.0;
  double best_width = std::numeric_limits<double>::infinity();
  double best_angle = 0.0;
  const std::size_t n = hull.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e = hull[(i + 1) % n] - hull[i];
    const double len = e.norm();
    if (len < 1e-12) continue;
    const Vec2 u = e / len;
    double width = 0.0;
    for (const Vec2& v : hull) width = std::max(width, std::abs(Cross(u, v - hull[i])));
    if (width < best_width - 1e-12) {
      best_width = width;
      best_angle = std::atan2(u.y(), u.x());
    }
  }
  double angle = std::fmod(best_angle, std::numbers::pi);
  if (angle < 0.0) angle += std::numbers::pi;
  if (angle > std::numbers::pi - 1e-12) angle = 0.0;
  return angle;
}

std::vector<Interval> LinePolygonIntervals(const Polygon& polygon, const Vec2& origin,
                                           const Vec2& dir) {
  const Vec2 nrm(-dir.y(), dir.x());
  std::vector<double> ts;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % n];
    const double sa = nrm.dot(a - origin);
    const double sb = nrm.dot(b - origin);
    if ((sa > 0.0) != (sb > 0.0)) {
      const Vec2 p = a + (b - a) * (sa / (sa - sb));
      ts.push_back(dir.dot(p - origin));
    }
  }
  std::sort(ts.begin(), ts.end());
  std::vector<Interval> out;
  for (std::size_t i = 0; i + 1 < ts.size(); i += 2) {
    if (ts[i + 1] > ts[i]) out.push_back({ts[i], ts[i + 1]});
  }
  return out;
}

namespace {

// t range where q + t * k lies in [lo, hi]; nullopt if empty.
std::optional<Interval> Slab(double q, double k, double lo, double hi) {
  if (std::abs(k) < 1e-15) {
    if (q < lo || q > hi) return std::nullopt;
    return Interval{-std::numeric_limits<double>::infinity(),
                    std::numeric_limits<double>::infinity()};
  }
  double t0 = (lo - q) / k;
  double t1 = (hi - q) / k;
  if (t0 > t1) std::swap(t0, t1);
  return Interval{t0, t1};
}

std::optional<Interval> LineDisc(const Vec2& origin, const Vec2& dir, const Vec2& c, double r) {
  const Vec2 w = origin - c;
  const double b = dir.dot(w);
  const double disc = b * b - (w.squaredNorm() - r * r);
  if (disc < 0.0) return std::nullopt;
  const double s = std::sqrt(disc);
  return Interval{-b - s, -b + s};
}

}  // namespace

std::optional<Interval> LineCapsuleInterval(const Vec2& origin, const Vec2& dir, const Vec2& a,
                                            const Vec2& b, double radius) {
  std::optional<Interval> result;
  auto merge = [&result](const std::optional<Interval>& iv) {
    if (!iv) return;
    if (!result) {
      result = iv;
    } else {
      result->lo = std::min(result->lo, iv->lo);
      result->hi = std::max(result->hi, iv->hi);
    }
  };
  merge(LineDisc(origin, dir, a, radius));
  merge(LineDisc(origin, dir, b, radius));
  const Vec2 ab = b - a;
  const double len = ab.norm();
  if (len > 1e-12) {
    const Vec2 u = ab / len;
    const Vec2 v(-u.y(), u.x());
    const auto s1 = Slab(u.dot(origin - a), u.dot(dir), 0.0, len);
    const auto s2 = Slab(v.dot(origin - a), v.dot(dir), -radius, radius);
    if (s1 && s2) {
      const Interval iv{std::max(s1->lo, s2->lo), std::min(s1->hi, s2->hi)};
      if (iv.lo <= iv.hi && std::isfinite(iv.lo) && std::isfinite(iv.hi)) merge(iv);
    }
  }
  return result;
}

std::vector<Interval> UnionIntervals(std::vector<Interval> intervals) {
  std::sort(intervals.begin(), intervals.end(),
            [](const Interval& a, const Interval& b) { return a.lo < b.lo; });
  std::vector<Interval> out;
  for (const Interval& iv : intervals) {
    if (iv.hi < iv.lo) continue;
    if (!out.empty() && iv.lo <= out.back().hi) {
      out.back().hi = std::max(out.back().hi, iv.hi);
    } else {
      out.push_back(iv);
    }
  }
  return out;
}

std::vector<Interval> SubtractIntervals(const std::vector<Interval>& keep,
                                        const std::vector<Interval>& remove) {
  const std::vector<Interval> cut = UnionIntervals(remove);
  std::vector<Interval> out;
  for (const Interval& k : UnionIntervals(keep)) {
    double lo = k.lo;
    for (const Interval& c : cut) {
      if (c.hi <= lo || c.lo >= k.hi) continue;
      if (c.lo > lo) out.push_back({lo, c.lo});
      lo = std::max(lo, c.hi);
      if (lo >= k.hi) break;
    }
    if (lo < k.hi) out.push_back({lo, k.hi});
  }
  return out;
}

std::vector<Interval> IntersectIntervals(const std::vector<Interval>& a,
                                         const std::vector<Interval>& b) {
  const std::vector<Interval> ua = UnionIntervals(a);
  const std::vector<Interval> ub = UnionIntervals(b);
  std::vector<Interval> out;
  std::size_t i = 0;
  std::size_t j = 0;
  while (i < ua.size() && j < ub.size()) {
    const double lo = std::max(ua[i].lo, ub[j].lo);
    const double hi = std::min(ua[i].hi, ub[j].hi);
    if (lo < hi) out.push_back({lo, hi});
    if (ua[i].hi < ub[j].hi) {
      ++i;
    } else {
      ++j;
    }
  }
  return out;
}

Polygon MakeRectangle(const Vec2& center, double width_m, double height_m) {
  const double hx = 0.5 * width_m;
  const double hy = 0.5 * height_m;
  return {center + Vec2(-hx, -hy), center + Vec2(hx, -hy), center + Vec2(hx, hy),
          center + Vec2(-hx, hy)};
}

Polygon MakeRoundedRectangle(const Vec2& center, double width_m, double height_m,
                             double corner_radius_m, int segments_per_corner) {
  const double hx = 0.5 * width_m;
  const double hy = 0.5 * height_m;
  const double r = std::min({corner_radius_m, hx, hy});
  if (r <= 0.0 || segments_per_corner < 1) return MakeRectangle(center, width_m, height_m);
  const Vec2 corners[4] = {Vec2(hx - r, -hy + r), Vec2(hx - r, hy - r), Vec2(-hx + r, hy - r),
                           Vec2(-hx + r, -hy + r)};
  const double start_angle[4] = {-0.5 * std::numbers::pi, 0.0, 0.5 * std::numbers::pi,
                                 std::numbers::pi};
  Polygon out;
  for (int c = 0; c < 4; ++c) {
    for (int k = 0; k <= segments_per_corner; ++k) {
      const double a = start_angle[c] + 0.5 * std::numbers::pi * k / segments_per_corner;
      out.push_back(center + corners[c] + r * UnitFromAngle(a));
    }
  }
  return out;
}

}  // namespace swima::planner
